#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::report {

/// The destination of an output is not acceptable (it holds data workcell did not write, say); the CLI
/// exits 2.
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writing an output failed (a full disk, a lost permission); the CLI exits 1. An earlier output of the
/// same name is left as it was.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The file workcell writes into every output folder: which tool wrote it and which files are its own.
inline constexpr std::string_view kManifestName = "workcell-manifest.json";
/// The manifest's schema; also written as schema_version into summary.json.
inline constexpr int kSchemaVersion = 1;

/// What a manifest says of the folder it is in.
struct Manifest {
  std::string workcell_version;
  int schema_version = 0;
  std::string command;
  std::vector<std::string> files;  // names relative to the folder, the manifest not included
};

/// The manifest of dir, or nullopt when it has none or it is not a workcell manifest.
std::optional<Manifest> readManifest(const std::filesystem::path& dir);

/// How an output folder is asked for.
struct OutputRequest {
  std::filesystem::path dir;             // where the output goes
  std::string option = "--out";          // how the user named it, for messages
  bool force = false;                    // a previous workcell output there may be replaced
  std::string command;                   // the command line, recorded in the manifest
  std::vector<std::filesystem::path> protected_paths;  // inputs (the job folder, its files): never replaced
};

/// Checks where an output may go and returns it resolved (absolute, links of its existing part followed).
/// Refuses with OutputRefused what OutputFolder refuses; with earlier_output_ok an earlier workcell output
/// there is accepted without force (the caller then decides what to do with it).
std::filesystem::path checkOutputDestination(const OutputRequest& request, bool earlier_output_ok);

/// A folder written all or nothing. The constructor checks the destination and makes a fresh staging
/// folder beside it (so a destination that cannot be written fails before any work); files go into
/// path(); commit() writes the manifest and swaps the staging folder in by one atomic rename exchange,
/// then removes the files of the previous output that its manifest names. Without commit() the staging
/// folder is removed and the destination is untouched. Refuses ., /, the home folder, folders holding
/// a protected path, existing files, symbolic links, non-empty folders without a workcell manifest, and
/// previous outputs unless forced, with OutputRefused.
class OutputFolder {
 public:
  explicit OutputFolder(OutputRequest request);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The staging folder files are written into.
  const std::filesystem::path& path() const { return staging_; }
  /// The destination.
  const std::filesystem::path& destination() const { return dir_; }
  /// Writes a file into the staging folder, checking every write, the flush and the close; throws
  /// WriteError with the file and the system's reason.
  void write(std::string_view name, std::string_view content) const;
  /// Puts the output in place. Throws WriteError (the destination then keeps what it had).
  void commit();

 private:
  void removeCreatedFolders() noexcept;
  OutputRequest request_;
  std::vector<std::filesystem::path> created_;  // folders made for the output, deepest first
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Writes content to file, checking every write, the flush and the close; throws WriteError.
void writeFileChecked(const std::filesystem::path& file, std::string_view content);

/// Writes content to a private file beside file and renames it over file: a failed write leaves file as
/// it was and nothing beside it; throws WriteError.
void replaceFileChecked(const std::filesystem::path& file, std::string_view content);

}  // namespace workcell::report

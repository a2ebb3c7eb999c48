#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "workcell/bt/tree.hpp"
#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Attaches itself to a tree's observers for its lifetime.
class StatusChangeLogger : public StatusObserver {
 public:
  explicit StatusChangeLogger(Tree& tree);
  ~StatusChangeLogger() override;
  StatusChangeLogger(const StatusChangeLogger&) = delete;
  StatusChangeLogger& operator=(const StatusChangeLogger&) = delete;
  /// When false, transitions to IDLE are not reported (the default for StdCoutLogger, as in BehaviorTree.CPP).
  void enableTransitionToIdle(bool on) { show_idle_ = on; }

 protected:
  bool showIdle() const { return show_idle_; }

 private:
  Tree& tree_;
  bool show_idle_ = true;
};

/// Prints every status change as "[   1.250] name  RUNNING -> SUCCESS".
class StdCoutLogger : public StatusChangeLogger {
 public:
  StdCoutLogger(Tree& tree, std::ostream& out);
  void onStatusChange(double timestamp, const TreeNode& node, NodeStatus prev, NodeStatus status) override;

 private:
  std::ostream& out_;
};

/// Writes BehaviorTree.CPP's FileLogger2 format (.btlog), which Groot2 replays: the magic
/// "BTCPP4-FileLogger2", protocol byte 1, the int32 length and text of the tree XML (with _uid metadata),
/// the int64 start time in microseconds, then 9 bytes per transition: 6 bytes of microseconds since the
/// start, uint16 node UID, uint8 status. All little-endian. Times are the tree clock's (simulation time).
class FileLogger2 : public StatusChangeLogger {
 public:
  /// Opens path (which must end in .btlog) and writes the header; throws RuntimeError when it cannot.
  FileLogger2(Tree& tree, const std::filesystem::path& path);
  ~FileLogger2() override;
  void onStatusChange(double timestamp, const TreeNode& node, NodeStatus prev, NodeStatus status) override;
  /// Writes buffered transitions to the file.
  void flush();

 private:
  std::ofstream file_;
  std::vector<char> buffer_;
};

/// A decoded .btlog file.
struct BtLog {
  std::uint8_t protocol = 0;
  std::string tree_xml;
  std::int64_t first_timestamp_usec = 0;
  struct Transition {
    std::uint64_t timestamp_usec;
    std::uint16_t uid;
    NodeStatus status;
  };
  std::vector<Transition> transitions;
};

/// Reads a .btlog file; throws RuntimeError on a file that is not one.
BtLog readBtLog(const std::filesystem::path& path);

}  // namespace workcell::bt

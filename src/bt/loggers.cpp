#include "workcell/bt/loggers.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>

#include "workcell/bt/errors.hpp"
#include "workcell/bt/xml_writer.hpp"

namespace workcell::bt {

namespace {
constexpr std::string_view kMagic = "BTCPP4-FileLogger2";
constexpr std::uint8_t kProtocol = 1;

void putLittleEndian(std::vector<char>& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::uint64_t getLittleEndian(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}
}  // namespace

StatusChangeLogger::StatusChangeLogger(Tree& tree) : tree_(tree) { tree_.context().addObserver(this); }
StatusChangeLogger::~StatusChangeLogger() { tree_.context().removeObserver(this); }

StdCoutLogger::StdCoutLogger(Tree& tree, std::ostream& out) : StatusChangeLogger(tree), out_(out) {
  enableTransitionToIdle(false);
}

void StdCoutLogger::onStatusChange(double timestamp, const TreeNode& node, NodeStatus prev, NodeStatus status) {
  if (status == NodeStatus::kIdle && !showIdle()) return;
  char line[64];
  std::snprintf(line, sizeof line, "[%9.3f] ", timestamp);
  out_ << line << node.name() << "  " << toString(prev) << " -> " << toString(status) << '\n';
}

FileLogger2::FileLogger2(Tree& tree, const std::filesystem::path& path) : StatusChangeLogger(tree) {
  if (path.extension() != ".btlog") {
    throw RuntimeError(path.string() + ": a FileLogger2 file must end in .btlog");
  }
  file_.open(path, std::ios::binary | std::ios::trunc);
  if (!file_) throw RuntimeError(path.string() + ": cannot open for writing");
  const std::string xml = writeTreeXml(tree, true, true);
  std::vector<char> header(kMagic.begin(), kMagic.end());
  header.push_back(static_cast<char>(kProtocol));
  putLittleEndian(header, static_cast<std::uint32_t>(xml.size()), 4);
  header.insert(header.end(), xml.begin(), xml.end());
  // the start time is the tree clock's, so that a replay is byte-identical for the same seed
  const auto start_usec = static_cast<std::int64_t>(std::llround(tree.context().clock().now() * 1e6));
  putLittleEndian(header, static_cast<std::uint64_t>(start_usec), 8);
  file_.write(header.data(), static_cast<std::streamsize>(header.size()));
}

FileLogger2::~FileLogger2() { flush(); }

void FileLogger2::onStatusChange(double timestamp, const TreeNode& node, NodeStatus, NodeStatus status) {
  const auto usec = static_cast<std::uint64_t>(std::llround(std::max(0.0, timestamp) * 1e6));
  putLittleEndian(buffer_, usec, 6);
  putLittleEndian(buffer_, node.uid(), 2);
  buffer_.push_back(static_cast<char>(status));
  if (buffer_.size() > (1U << 16)) flush();
}

void FileLogger2::flush() {
  if (!buffer_.empty()) {
    file_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }
  file_.flush();
}

BtLog readBtLog(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeError(path.string() + ": cannot open");
  const std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t fixed = kMagic.size() + 1 + 4;
  if (data.size() < fixed || std::memcmp(data.data(), kMagic.data(), kMagic.size()) != 0) {
    throw RuntimeError(path.string() + ": not a FileLogger2 file (no BTCPP4-FileLogger2 magic)");
  }
  BtLog log;
  log.protocol = static_cast<std::uint8_t>(data[kMagic.size()]);
  const auto xml_size = static_cast<std::size_t>(getLittleEndian(data.data() + kMagic.size() + 1, 4));
  if (data.size() < fixed + xml_size + 8) throw RuntimeError(path.string() + ": truncated header");
  log.tree_xml.assign(data.data() + fixed, xml_size);
  std::size_t pos = fixed + xml_size;
  log.first_timestamp_usec = static_cast<std::int64_t>(getLittleEndian(data.data() + pos, 8));
  pos += 8;
  if ((data.size() - pos) % 9 != 0) throw RuntimeError(path.string() + ": truncated transition record");
  for (; pos < data.size(); pos += 9) {
    log.transitions.push_back({getLittleEndian(data.data() + pos, 6),
                               static_cast<std::uint16_t>(getLittleEndian(data.data() + pos + 6, 2)),
                               static_cast<NodeStatus>(data[pos + 8])});
  }
  return log;
}

}  // namespace workcell::bt

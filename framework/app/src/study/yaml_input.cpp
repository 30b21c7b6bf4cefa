#include "narrowgap/study/yaml_input.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "narrowgap/error.h"

namespace narrowgap {

namespace {

std::string fileKind(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::fifo:
      return "a pipe";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

std::string mib(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g MiB", static_cast<double>(bytes) / (1u << 20));
  return text;
}

}  // namespace

std::string readYamlText(const std::filesystem::path& file, const std::string& source, const InputLimits& limits) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw InputError(source, 0, "", "expected an existing file, got no such file");
  if (std::filesystem::is_directory(status)) throw InputError(source, 0, "", "expected a file, got a directory");
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(source, 0, "", "expected a regular file, got " + fileKind(status.type()));
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(source, 0, "", "expected a readable file, got: " + ec.message());
  const std::string limit_text =
      "at most " + mib(limits.file_size_bytes) + " (limits.file_size; raise it with --set limits.file_size=MIB)";
  if (size > limits.file_size_bytes) {
    throw InputError(source, 0, "", "expected a file of " + limit_text + ", got " + mib(size));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(source, 0, "", "expected a readable file, got one that cannot be opened");
  // Read no more than the limit even if the file grows meanwhile.
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(source, 0, "", "expected a readable file, got a read error");
  return text;
}

std::size_t invalidUtf8At(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    int length = 0;
    unsigned lo = 0x80;  // allowed range of the second byte (no overlongs, no surrogates, <= U+10FFFF)
    unsigned hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + length > n) return i;
    if (s[i + 1] < lo || s[i + 1] > hi) return i;
    for (int k = 2; k < length; ++k) {
      if (s[i + k] < 0x80 || s[i + k] > 0xBF) return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

std::string invalidUtf8Message(std::string_view text, std::size_t at) {
  char byte[8];
  std::snprintf(byte, sizeof(byte), "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[at])));
  return "expected UTF-8 text, got the byte " + std::string(byte) + " at byte " + std::to_string(at + 1) +
         " that is not valid UTF-8";
}

namespace {

// A scalar counts as one node more per this many bytes of its text.
constexpr std::size_t kScalarBytesPerNode = 64;

// The scan: one frame per open map or list, for the dotted key of the node
// at hand and the size of anchored nodes.
class Scanner : public YAML::EventHandler {
 public:
  Scanner(std::string source, bool with_lines, std::string key, const InputLimits& limits)
      : source_(std::move(source)), with_lines_(with_lines), root_key_(std::move(key)), limits_(limits) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { pending_anchor_name_ = name; }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    beginNode(mark, anchor);
    endNode(anchor, count_ - 1);
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    const bool is_key = !frames_.empty() && frames_.back().map && frames_.back().expect_key;
    const std::uint64_t start = count_;
    const std::string key = beginNode(mark, anchor);
    if (const std::size_t at = invalidUtf8At(value); at != std::string_view::npos) {
      fail(mark, key, (is_key ? "a key: " : "") + invalidUtf8Message(value, at));
    }
    if (is_key) frames_.back().key = value;
    // Long text weighs more: an alias to a scalar of megabytes, repeated,
    // would otherwise copy gigabytes within the node budget.
    add(mark, key, value.size() / kScalarBytesPerNode, "");
    endNode(anchor, start);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const std::string key = nodeKey(mark);
    if (anchor >= anchors_.size() || anchors_[anchor].open) {
      fail(mark, key,
           "expected an alias to a node written before it, got *" + anchorName(anchor) +
               " inside the node it names (a recursive alias)");
    }
    add(mark, key, anchors_[anchor].size, "*" + anchorName(anchor));
    if (!frames_.empty() && frames_.back().map && frames_.back().expect_key) frames_.back().key = "?";
    advanceParent();
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    openCollection(mark, anchor, false);
  }
  void OnSequenceEnd() override { closeCollection(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    openCollection(mark, anchor, true);
  }
  void OnMapEnd() override { closeCollection(); }

 private:
  struct Frame {
    bool map = false;
    bool expect_key = true;  // maps: the next node is a key
    std::size_t index = 0;   // lists: the next item's index
    std::string key;         // maps: the key of the value at hand
    std::string path;        // this collection's dotted key
    YAML::anchor_t anchor = 0;
    std::uint64_t start = 0;  // count_ when it opened
  };
  struct Anchor {
    std::string name;
    bool open = false;
    std::uint64_t size = 0;  // nodes, aliases expanded
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& key, const std::string& message) const {
    throw InputError(source_, with_lines_ && mark.line >= 0 ? mark.line + 1 : 0, key, message);
  }

  std::string anchorName(YAML::anchor_t anchor) const {
    return anchor < anchors_.size() && !anchors_[anchor].name.empty() ? anchors_[anchor].name : "?";
  }

  // The dotted key of the node that starts now.
  std::string nodeKey(const YAML::Mark&) const {
    if (frames_.empty()) return root_key_;
    const Frame& top = frames_.back();
    const std::string part = top.map ? (top.expect_key ? std::string() : top.key) : std::to_string(top.index);
    if (part.empty()) return top.path;
    return top.path.empty() ? part : top.path + "." + part;
  }

  void add(const YAML::Mark& mark, const std::string& key, std::uint64_t nodes, const std::string& what) {
    if (nodes > limits_.yaml_nodes || count_ > limits_.yaml_nodes - nodes) {
      fail(mark, key,
           "expected at most " + std::to_string(limits_.yaml_nodes) +
               " YAML nodes with aliases expanded (limits.yaml_nodes; raise it with --set limits.yaml_nodes=N), got "
               "more" +
               (what.empty() ? std::string() : " (" + what + " alone expands to " + std::to_string(nodes) + ")"));
    }
    count_ += nodes;
  }

  void registerAnchor(YAML::anchor_t anchor) {
    if (anchor == 0) return;
    if (anchors_.size() <= anchor) anchors_.resize(anchor + 1);
    anchors_[anchor].name = pending_anchor_name_;
    anchors_[anchor].open = true;
    pending_anchor_name_.clear();
  }

  std::string beginNode(const YAML::Mark& mark, YAML::anchor_t anchor) {
    const std::string key = nodeKey(mark);
    registerAnchor(anchor);
    add(mark, key, 1, "");
    return key;
  }

  void endNode(YAML::anchor_t anchor, std::uint64_t start) {
    if (anchor != 0) {
      anchors_[anchor].open = false;
      anchors_[anchor].size = count_ - start;
    }
    advanceParent();
  }

  void advanceParent() {
    if (frames_.empty()) return;
    Frame& top = frames_.back();
    if (top.map) {
      top.expect_key = !top.expect_key;
    } else {
      ++top.index;
    }
  }

  void openCollection(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    const bool is_key = !frames_.empty() && frames_.back().map && frames_.back().expect_key;
    Frame frame;
    frame.map = map;
    frame.path = beginNode(mark, anchor);
    frame.anchor = anchor;
    frame.start = count_ - 1;
    if (is_key) frames_.back().key = "?";  // a map or list as key: the study reader refuses it
    if (static_cast<int>(frames_.size()) >= limits_.yaml_depth) {
      fail(mark, frame.path,
           "expected maps and lists nested at most " + std::to_string(limits_.yaml_depth) +
               " deep (limits.yaml_depth; raise it with --set limits.yaml_depth=N), got deeper");
    }
    frames_.push_back(std::move(frame));
  }

  void closeCollection() {
    const Frame frame = std::move(frames_.back());
    frames_.pop_back();
    endNode(frame.anchor, frame.start);
  }

  std::string source_;
  bool with_lines_;
  std::string root_key_;
  const InputLimits& limits_;
  std::vector<Frame> frames_;
  std::vector<Anchor> anchors_;  // by yaml-cpp's anchor id (1, 2, ...)
  std::string pending_anchor_name_;
  std::uint64_t count_ = 0;
};

}  // namespace

void checkYamlText(const std::string& text, const std::string& source, bool with_lines, const std::string& key,
                   const InputLimits& limits) {
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    Scanner scanner(source, with_lines, key, limits);
    parser.HandleNextDocument(scanner);
  } catch (const YAML::Exception&) {
    // Syntax: reported by the caller's own parse with its usual message.
  }
}

}  // namespace narrowgap

#include "load/loader_json.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "superblock/host/limits.hpp"

namespace superblock::detail {

std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t index) {
  index = std::min(index, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < index; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return {line, index - line_start + 1};
}

std::string childPointer(const std::string& pointer, const std::string& key) {
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string childPointer(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string jsonTypeName(const Json& value) {
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "a boolean";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  return "null";
}

Location withPointer(Location l, std::string pointer) {
  l.pointer = std::move(pointer);
  return l;
}

void checkKeys(const Json& obj, const std::vector<std::string>& allowed, const Location& where,
               const std::string& what) {
  for (const auto& [key, value] : obj.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw Error(ErrorCode::UnknownKey, withPointer(where, childPointer(where.pointer, key)),
                "unknown key '" + key + "'" + (what.empty() ? "" : " in " + what) +
                    didYouMean(key, allowed) + " (allowed: " + list + ")");
  }
}

const std::string& requireString(const Json& obj, const std::string& key, const Location& where,
                                 const std::string& what) {
  if (!obj.contains(key))
    throw Error(ErrorCode::MissingKey, where, what + " needs \"" + key + "\"");
  const Json& v = obj[key];
  if (!v.is_string())
    throw Error(ErrorCode::ParamKind, withPointer(where, childPointer(where.pointer, key)),
                "\"" + key + "\" must be a string, got " + jsonTypeName(v));
  return v.get_ref<const std::string&>();
}

std::string suggestion(const std::string& key, const std::vector<std::string>& declared,
                       const std::string& noun) {
  if (declared.empty()) return " (it has no " + noun + ")";
  std::string s = didYouMean(key, declared);
  if (!s.empty()) return s;
  if (declared.size() == 1) return "; did you mean '" + declared.front() + "'?";
  std::string list;
  for (const auto& d : declared) list += (list.empty() ? "" : ", ") + d;
  return " (its " + noun + ": " + list + ")";
}

namespace {

// Follows the parser's events to know the pointer of the value being read, so that a repeated key
// (which nlohmann silently overwrites) can be reported where it is.
// Refuses nesting deeper than limits::kMaxJsonDepth as it is read, before the document exists.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& file) : file_(file) {}

  bool operator()(int, nlohmann::detail::parse_event_t event, Json& parsed) {
    using E = nlohmann::detail::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        enterValue();
        if (stack_.size() >= static_cast<std::size_t>(limits::kMaxJsonDepth))
          throw Error(ErrorCode::Json, {file_, pointer(stack_.size()), ""},
                      std::string("JSON nested deeper than ") + std::to_string(limits::kMaxJsonDepth) +
                          " levels of arrays and objects: the " + (event == E::object_start ? "object" : "array") +
                          " here is at level " + std::to_string(stack_.size() + 1));
        stack_.push_back({event == E::object_start, {}, {}, 0});
        break;
      case E::key: {
        Frame& f = stack_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) duplicate_ = {pointer(stack_.size() - 1), f.key};
        break;
      }
      case E::value:
        enterValue();
        break;
      case E::object_end:
      case E::array_end:
        stack_.pop_back();
        break;
    }
    return true;
  }

  // The first duplicate: pointer of the object and the key.
  const std::optional<std::pair<std::string, std::string>>& duplicate() const { return duplicate_; }

 private:
  struct Frame {
    bool is_object;
    std::set<std::string> keys;
    std::string key;
    std::size_t next_index;  // arrays: index of the next element
    std::size_t index = 0;   // arrays: index of the current element
  };

  void enterValue() {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (!f.is_object) f.index = f.next_index++;
  }

  // Pointer of the container at depth `depth` (0 = root).
  std::string pointer(std::size_t depth) const {
    std::string p;
    for (std::size_t i = 0; i < depth; ++i) {
      const Frame& f = stack_[i];
      p = f.is_object ? childPointer(p, f.key) : childPointer(p, f.index);
    }
    return p;
  }

  const std::string& file_;
  std::vector<Frame> stack_;
  std::optional<std::pair<std::string, std::string>> duplicate_;
};

std::string stripNlohmannPrefix(const std::string& what) {
  // "[json.exception.parse_error.101] parse error at line 2, column 10: syntax error ..."
  const auto colon = what.find(": ");
  std::string message = colon == std::string::npos ? what : what.substr(colon + 2);
  // "...; last read: '<text>'" quotes the file, which the line and column locate already.
  if (const auto last = message.find("; last read: '"); last != std::string::npos) {
    const auto end = message.find("'; ", last + 14);  // "; expected ..." may follow
    message.erase(last, end == std::string::npos ? std::string::npos : end + 1 - last);
  }
  return message;
}

}  // namespace

Json parseJsonText(const std::string& text, const std::string& file) {
  DuplicateKeyCheck check(file);
  Json doc;
  try {
    doc = Json::parse(text, std::ref(check));
  } catch (const nlohmann::json::parse_error& e) {
    const auto [line, column] = lineColumn(text, e.byte == 0 ? 0 : e.byte - 1);
    throw Error(ErrorCode::Json, {file, "", ""},
                "invalid JSON at line " + std::to_string(line) + ", column " +
                    std::to_string(column) + ": " + stripNlohmannPrefix(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // "number overflow parsing '1e400'": no byte offset, so locate the literal in the text.
    const std::string what = e.what();
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    const std::string literal = q1 != std::string::npos && q2 > q1 ? what.substr(q1 + 1, q2 - q1 - 1) : "";
    const auto at = literal.empty() ? std::string::npos : text.find(literal);
    if (e.id != 406 || at == std::string::npos)
      throw Error(ErrorCode::Json, {file, "", ""}, "invalid JSON: " + stripNlohmannPrefix(what));
    const auto [line, column] = lineColumn(text, at);
    throw Error(ErrorCode::Json, {file, "", ""},
                "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) +
                    ": number " + literal + " is out of the range of a double (|x| < 1.8e308)");
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::Json, {file, "", ""}, "invalid JSON: " + stripNlohmannPrefix(e.what()));
  }
  if (const auto& dup = check.duplicate())
    throw Error(ErrorCode::Json, {file, dup->first, ""},
                "key '" + dup->second + "' appears more than once in this object");
  return doc;
}

namespace {

std::string fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string whyNotReadable(const struct stat& st, std::uint64_t max_bytes) {
  if (!S_ISREG(st.st_mode)) return "is " + fileKind(st.st_mode) + ", not a regular file";
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    return "is " + std::to_string(st.st_size) + " bytes, above the limit of " + std::to_string(max_bytes) + " bytes";
  return "";
}

}  // namespace

std::optional<std::string> readTextFile(const std::filesystem::path& path, std::string* why, std::uint64_t max_bytes) {
  const auto failed = [&](const std::string& reason) -> std::optional<std::string> {
    if (why) *why = reason;
    return std::nullopt;
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return failed(std::string("cannot be opened: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return failed(std::string("cannot be examined: ") + std::strerror(errno));
  if (std::string reason = whyNotReadable(st, max_bytes); !reason.empty()) return failed(reason);
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t have = 0;
  for (;;) {  // to the end of the file, which may have grown since fstat, up to the limit
    if (have > max_bytes)
      return failed("grew above the limit of " + std::to_string(max_bytes) + " bytes while read");
    if (have == text.size())
      text.resize(std::min<std::size_t>(std::max<std::size_t>(2 * text.size(), 4096), max_bytes + 1));
    const ssize_t n = ::read(fd, text.data() + have, text.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return failed(std::string("cannot be read: ") + std::strerror(errno));
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  text.resize(have);
  return text;
}

std::string whyNotDataFile(const std::filesystem::path& path, std::uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  if (S_ISDIR(st.st_mode)) return "";  // the block says what it expected instead
  return whyNotReadable(st, max_bytes);
}

}  // namespace superblock::detail

#include <siglab/run/json_text.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace siglab::run {
namespace {

using nlohmann::json;

// A SAX handler that builds the document with nlohmann's own DOM builder and keeps, beside it,
// where in the document the parser is: the key path for messages and the depth for the limit.
class TrackingSax {
 public:
  TrackingSax(json& result, const std::string& source) : dom_(result, true), source_(source) {}

  bool null() { return value(dom_.null()); }
  bool boolean(bool v) { return value(dom_.boolean(v)); }
  bool number_integer(json::number_integer_t v) { return value(dom_.number_integer(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return value(dom_.number_unsigned(v)); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return value(dom_.number_float(v, s)); }
  bool string(json::string_t& v) { return value(dom_.string(v)); }
  bool binary(json::binary_t& v) { return value(dom_.binary(v)); }

  bool start_object(std::size_t n) {
    enter(false);
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    frames_.back().name = k;
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return value(dom_.end_object());
  }
  bool start_array(std::size_t n) {
    enter(true);
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return value(dom_.end_array());
  }

  bool parse_error(std::size_t position, const std::string& /*last_token*/, const nlohmann::detail::exception& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 9: ..." -> the part after "] ".
    if (const auto cut = what.find("] "); cut != std::string::npos) what = what.substr(cut + 2);
    if (e.id == 406) what = "a number out of range (beyond +-1.8e308): " + what;  // 1e400 and friends
    throw ConfigError(source_ + ": not valid JSON" + where() + ": " + what + " (byte " + std::to_string(position) + ")");
  }

 private:
  struct Frame {
    bool array;
    size_t index = 0;
    std::string name;
  };

  // Every complete value in an array moves the path on to the next element.
  bool value(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }

  void enter(bool array) {
    if (int(frames_.size()) >= kMaxJsonDepth)
      throw ConfigError(source_ + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels" + where());
    frames_.push_back({array, 0, {}});
  }

  std::string where() const {
    std::string path;
    for (const Frame& f : frames_) {
      if (f.array) {
        path += '[';
        path += std::to_string(f.index);
        path += ']';
      } else if (!f.name.empty()) {
        if (!path.empty()) path += '.';
        path += f.name;
      }
    }
    if (path.size() > 80) path = path.substr(0, 77) + "...";  // a path 64 levels deep says nothing more
    return path.empty() ? "" : " at " + path;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& source_;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_json_text(std::string_view text, const std::string& source) {
  json result;
  TrackingSax sax(result, source);
  json::sax_parse(text.begin(), text.end(), &sax);
  return result;
}

json load_json_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ConfigError(path + ": cannot open config file: it is a directory");
  std::ifstream in(path);
  if (!in) {
    const int why = errno;
    throw ConfigError(path + ": cannot open config file: " +
                      (fs::exists(path, ec) ? std::string(std::strerror(why)) : std::string("no such file")));
  }
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read config file: " + std::strerror(errno));
  if (text.str().find_first_not_of(" \t\r\n") == std::string::npos)
    throw ConfigError(path + ": the file is empty (a config is a JSON object)");
  return parse_json_text(text.str(), path);
}

}  // namespace siglab::run

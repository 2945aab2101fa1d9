#include "strict_json.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"

namespace meniscus::scene {

namespace {

using Json = nlohmann::json;

// Reads the text as nlohmann's SAX parser reports it, without building a document: keeps the keys
// of each open object to find a repeated one, and nlohmann's message for a grammar error.
class StrictReader : public nlohmann::json_sax<Json> {
 public:
  explicit StrictReader(std::string_view text) : text_(text) {}
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    open_.push_back(Open{});
    return true;
  }
  bool key(string_t& key) override {
    Open& object = open_.back();
    object.last_key = key;
    if (object.keys.insert(key).second) return true;
    error_ = "the key \"" + path() + "\" appears twice";
    return false;
  }
  bool end_object() override {
    open_.pop_back();
    return true;
  }
  // Arrays open a level without keys, so that a path names the object a key is in.
  bool start_array(std::size_t) override {
    Open array;
    array.in_array = true;
    open_.push_back(std::move(array));
    return true;
  }
  bool end_array() override {
    open_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    // "[json.exception.parse_error.101] parse error at line 3, column 1: syntax error ...": the
    // bracketed id is nlohmann's, not the user's.
    error_ = e.what();
    if (const auto id_end = error_.find("] "); error_.starts_with("[json.exception."))
      error_.erase(0, id_end + 2);
    // A number too large for a double is reported without its place: add it.
    if (error_.find(" at line ") == std::string::npos) error_ += " at " + place(position);
    return false;
  }
  const std::string& error() const { return error_; }

 private:
  struct Open {
    bool in_array = false;
    std::set<std::string> keys;
    std::string last_key;
  };
  // "line L, column C" of the byte POSITION (counted from 1, as nlohmann counts).
  std::string place(std::size_t position) const {
    const std::string_view before = text_.substr(0, std::min(position, text_.size()));
    const std::size_t line_start = before.rfind('\n');
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t column =
        line_start == std::string_view::npos ? before.size() : before.size() - line_start - 1;
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
  }
  std::string path() const {
    std::string dotted;
    for (const Open& level : open_) {
      if (level.in_array) continue;
      if (!dotted.empty()) dotted += '.';
      dotted += level.last_key;
    }
    return dotted;
  }

  std::string_view text_;
  std::vector<Open> open_;
  std::string error_;
};

}  // namespace

void check_strict_json(std::string_view text, std::string_view source) {
  StrictReader reader(text);
  if (!Json::sax_parse(text.begin(), text.end(), &reader))
    throw InputError(printable(source), "not valid JSON: " + printable(reader.error()));
}

}  // namespace meniscus::scene

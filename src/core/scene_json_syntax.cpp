// The scene file's JSON syntax: nlohmann's SAX parser with a handler that builds the document
// and stops at the first problem, located by line and column.
#include "core/scene_json_syntax.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "core/scene_json.hpp"
#include "core/scene_rules.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

using nlohmann::json;

// "line L, column C" of a byte offset, for syntax errors.
std::string locate(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k + 1 < byte && k < text.size(); ++k) {
    if (text[k] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line 1,
// column 2: "; keep only what follows (we say where ourselves). It quotes the token it stopped
// at, which is the file's text and may be long: escaped and bounded like every quote.
std::string syntaxDetail(const std::string& what) {
  std::string detail = what;
  if (detail.rfind("[json.exception.", 0) == 0) detail = detail.substr(detail.find("] ") + 2);
  if (detail.rfind("parse error", 0) == 0 && detail.find(": ") != std::string::npos)
    detail = detail.substr(detail.find(": ") + 2);
  return terminalSafe(detail, 160);
}

// The parser's input: the bytes of the text, with the furthest position read kept where the SAX
// handler can see it (nlohmann tells a handler where it is only on errors).
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  TrackingIterator(const char* at, const char** furthest) : at_(at), furthest_(furthest) {}
  reference operator*() const { return *at_; }
  TrackingIterator& operator++() {
    *furthest_ = ++at_;
    return *this;
  }
  bool operator==(const TrackingIterator& other) const { return at_ == other.at_; }
  bool operator!=(const TrackingIterator& other) const { return at_ != other.at_; }

 private:
  const char* at_;
  const char** furthest_;
};

// Builds the document as nlohmann's own DOM parser does, in time linear in the input, and checks
// while it parses what the document cannot show afterwards: duplicate keys (nlohmann keeps the
// last one), the nesting depth (deep nesting costs stack when the document is destroyed), and
// numbers too small for a double (strtod rounds 1e-400 to 0 without a word). The first problem
// stops the parse. (nlohmann's callback parser, used before, scans the whole parent container
// for discarded values at the end of every object: quadratic in `[{},{},…]`.)
class SceneSax {
 public:
  enum class Problem { None, Syntax, NumberRange, TooSmall, TooDeep, Duplicate };

  SceneSax(std::string_view text, const char* const* furthest) : text_(text), furthest_(furthest) {}

  bool null() { return value(nullptr); }
  bool boolean(bool b) { return value(b); }
  bool number_integer(json::number_integer_t n) { return value(n); }
  bool number_unsigned(json::number_unsigned_t n) { return value(n); }
  bool number_float(json::number_float_t x, const std::string& token) {
    if (x == 0 && token.find_first_of("123456789") < token.find_first_of("eE")) {
      // The token ends where reading stopped, or one byte before (the lexer reads one ahead).
      const std::size_t read = static_cast<std::size_t>(*furthest_ - text_.data());
      std::size_t start = read >= token.size() ? read - token.size() : 0;
      if (text_.substr(start, token.size()) != token && start > 0) --start;
      return stop(Problem::TooSmall, start + 1, token);
    }
    return value(x);
  }
  bool string(std::string& text) { return value(std::move(text)); }
  bool binary(json::binary_t&) { return stop(Problem::Syntax, 0, "binary value"); }  // not in JSON text
  bool start_object(std::size_t) { return open(json::value_t::object); }
  bool start_array(std::size_t) { return open(json::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& key) {
    Frame& object = frames_.back();
    if (object.container->find(key) != object.container->end()) {
      detail_ = fieldPath(pathOfOpenContainer(), key);
      problem_ = Problem::Duplicate;
      return false;
    }
    object.key = std::move(key);
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    // 406: a number beyond double's range; nlohmann's message names it, the position follows it.
    if (e.id == 406) {
      const std::string what = e.what();
      const std::size_t open = what.find('\''), close = what.rfind('\'');
      const std::string number =
          open != std::string::npos && close > open + 1 ? what.substr(open + 1, close - open - 1) : "";
      return stop(Problem::NumberRange, position >= number.size() ? position - number.size() + 1 : 1, number);
    }
    return stop(Problem::Syntax, position, e.what());
  }

  json& document() { return root_; }
  Problem problem() const { return problem_; }
  std::size_t byte() const { return byte_; }  // 1-based, as nlohmann counts
  const std::string& detail() const { return detail_; }

 private:
  struct Frame {
    json* container;
    std::size_t elements = 0;  // arrays: the elements so far (the open one is the last)
    std::string key;           // objects: the key of the value being read
  };

  template <typename T>
  bool value(T&& v) {
    place(json(std::forward<T>(v)));
    return true;
  }
  json* place(json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& parent = frames_.back();
    if (parent.container->is_array()) {
      ++parent.elements;
      parent.container->push_back(std::move(v));  // only the closed siblings move
      return &parent.container->back();
    }
    json& slot = (*parent.container)[parent.key];
    slot = std::move(v);
    return &slot;
  }
  bool open(json::value_t type) {
    if (static_cast<int>(frames_.size()) >= kMaxJsonDepth) {
      problem_ = Problem::TooDeep;
      return false;
    }
    frames_.push_back(Frame{place(json(type)), 0, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  bool stop(Problem problem, std::size_t byte, std::string detail) {
    problem_ = problem;
    byte_ = byte;
    detail_ = std::move(detail);
    return false;
  }
  // lights[1].attenuation: the JSON path of the innermost open container.
  std::string pathOfOpenContainer() const {
    std::string out;
    for (std::size_t k = 0; k + 1 < frames_.size(); ++k) {
      const Frame& parent = frames_[k];
      out = parent.container->is_array() ? out + "[" + std::to_string(parent.elements - 1) + "]"
                                         : fieldPath(out, parent.key);
    }
    return out;
  }

  std::string_view text_;
  const char* const* furthest_;
  json root_;
  std::vector<Frame> frames_;
  Problem problem_ = Problem::None;
  std::size_t byte_ = 0;
  std::string detail_;
};

}  // namespace

std::string fieldPath(const std::string& path, const std::string& key) {
  const std::string safe = terminalSafe(key);
  return path.empty() ? safe : path + "." + safe;
}

json parseSceneDocument(std::string_view text, const std::string& sourceName) {
  // nlohmann ends the input at a NUL byte, as if the text stopped there: whatever follows one
  // would be ignored. JSON text has none (not even inside strings, where control characters
  // must be escaped), so the first is an error.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw SceneError(sourceName, locate(text, nul + 1),
                     "invalid JSON: a NUL byte (a scene file is UTF-8 text, which has none)");
  const char* furthest = text.data();
  SceneSax sax(text, &furthest);
  json::sax_parse(TrackingIterator(text.data(), &furthest),
                  TrackingIterator(text.data() + text.size(), &furthest), &sax, json::input_format_t::json,
                  /*strict=*/true, /*ignore_comments=*/false);
  switch (sax.problem()) {
    case SceneSax::Problem::None: break;
    case SceneSax::Problem::Syntax:
      throw SceneError(sourceName, locate(text, sax.byte()), "invalid JSON: " + syntaxDetail(sax.detail()));
    case SceneSax::Problem::NumberRange:
      throw SceneError(
          sourceName, locate(text, sax.byte()),
          "numbers must be finite doubles (about ±1.8e308 at most) (got " + terminalSafe(sax.detail()) + ")");
    case SceneSax::Problem::TooSmall:
      throw SceneError(
          sourceName, locate(text, sax.byte()),
          "numbers must be 0 or at least about 4.9e-324 in magnitude, the smallest double (got " +
              terminalSafe(sax.detail()) + ", which would silently become 0)");
    case SceneSax::Problem::TooDeep:
      throw SceneError(sourceName, "(top level)",
                       "nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
    case SceneSax::Problem::Duplicate:
      throw SceneError(sourceName, sax.detail(), "key appears twice in the same object (each key once)");
  }
  return std::move(sax.document());
}

}  // namespace eggshade

// JSON for diagnostics (core/json_text.hpp): a string that is not UTF-8 is escaped, not fatal.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/json_text.hpp"

namespace eggshade {
namespace {

TEST(JsonText, ValidTextIsWrittenAsDumpWritesIt) {
  nlohmann::ordered_json value = {{"name", "jajko-ąę.json"}, {"toasts", {"line\none", "tab\t"}}, {"n", 1.5}};
  EXPECT_EQ(jsonText(value), value.dump());
  EXPECT_EQ(jsonText(value, 1), value.dump(1));
}

TEST(JsonText, BytesThatAreNotUtf8AreEscapedInValuesAndKeys) {
  const std::string bad = "scene-\xff\xfe.json";
  nlohmann::ordered_json value;
  value["toasts"] = {"opened " + bad, "fine"};
  value["widgets"] = {{"recent:" + bad, {1, 2, 3, 4}}};
  EXPECT_THROW(static_cast<void>(value.dump()), nlohmann::json::type_error);  // what ended the viewer
  const std::string text = jsonText(value);
  EXPECT_EQ(
      text,
      R"({"toasts":["opened scene-\\xff\\xfe.json","fine"],"widgets":{"recent:scene-\\xff\\xfe.json":[1,2,3,4]}})");
  EXPECT_TRUE(nlohmann::json::accept(text));  // valid JSON, valid UTF-8
  nlohmann::json plain = {{"a", "\xc3"}};     // a cut UTF-8 sequence, in the unordered kind
  EXPECT_EQ(jsonText(plain), R"({"a":"\\xc3"})");
}

}  // namespace
}  // namespace eggshade

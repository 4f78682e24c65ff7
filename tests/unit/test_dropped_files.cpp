// What a dropped item may open (app/state/dropped_files.hpp): local file URIs and plain paths, decoded
// strictly; other schemes, other hosts, relative names, %00 and malformed escapes refused.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "app/state/dropped_files.hpp"
#include "app/state/messages.hpp"

namespace eggshade {
namespace {

std::string opened(const std::string& item) {
  const auto result = localPathFromDrop(item);
  return std::holds_alternative<std::string>(result) ? std::get<std::string>(result) : "REFUSED";
}

std::string refusal(const std::string& item) {
  const auto result = localPathFromDrop(item);
  return std::holds_alternative<DropRefusal>(result) ? std::get<DropRefusal>(result).message : "";
}

}  // namespace

TEST(DroppedFiles, LocalFileUrisAndPlainPathsOpen) {
  EXPECT_EQ(opened("file:///home/u/good.json"), "/home/u/good.json");
  EXPECT_EQ(opened("file://localhost/home/u/good.json"), "/home/u/good.json");
  EXPECT_EQ(opened("FILE://LocalHost/a.json"), "/a.json");
  EXPECT_EQ(opened("file:/home/u/a.json"), "/home/u/a.json");  // RFC 8089's short form
  EXPECT_EQ(opened("file:///home/u/with%20space%2525.json"), "/home/u/with space%25.json");
  EXPECT_EQ(opened("file:///z/%C5%BC%C3%B3%C5%82w.json"), "/z/\xC5\xBC\xC3\xB3\xC5\x82w.json");
  EXPECT_EQ(opened("file:///a/new%0Aline.json"), "/a/new\nline.json");
  // A plain path is taken as it is: its % is a character of the name.
  EXPECT_EQ(opened("/home/u/100%.json"), "/home/u/100%.json");
}

TEST(DroppedFiles, ANulEscapeOrAMalformedOneIsRefused) {
  EXPECT_NE(refusal("file:///home/u/good%00.json").find("%00"), std::string::npos);
  for (const char* bad :
       {"file:///a%", "file:///a%4", "file:///a%zz.json", "file:///a%4g.json", "file:///a%%41"})
    EXPECT_NE(refusal(bad).find("malformed percent-escape"), std::string::npos) << bad;
}

TEST(DroppedFiles, WhatIsNotAFileOnThisComputerIsRefused) {
  EXPECT_NE(refusal("http://example.com/scene.json").find("http: addresses cannot be opened"),
            std::string::npos);
  EXPECT_NE(refusal("sftp://host/scene.json").find("sftp:"), std::string::npos);
  EXPECT_NE(refusal("file://otherhost/scene.json").find("another computer"), std::string::npos);
  EXPECT_NE(refusal("relative/scene.json").find("relative name"), std::string::npos);
  EXPECT_NE(refusal("").find("relative name"), std::string::npos);
  EXPECT_NE(refusal("file://").find("without an absolute path"), std::string::npos);
  EXPECT_NE(refusal("file:relative.json").find("without an absolute path"), std::string::npos);
  // The message quotes the item terminal-safe, on one line.
  EXPECT_EQ(refusal("http://x/\x1b[2J\n.json").find('\n'), std::string::npos);
  EXPECT_EQ(refusal("http://x/\x1b[2J.json").find('\x1b'), std::string::npos);
}

TEST(DroppedFiles, TheRefusalSpeaksTheInterfacesLanguage) {
  setLanguage(Language::Polish);
  const std::string other = refusal("file://otherhost/scene.json");
  const std::string http = refusal("http://example.com/scene.json");
  setLanguage(Language::English);
  EXPECT_EQ(
      other.rfind("upuszczony file://otherhost/scene.json: plik na innym komputerze (host otherhost)", 0), 0u)
      << other;
  EXPECT_NE(http.find("adresów http: nie można otworzyć"), std::string::npos) << http;
}

}  // namespace eggshade

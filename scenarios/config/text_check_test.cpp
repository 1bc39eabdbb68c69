#include "scenarios/config/text_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/config/document.hpp"

namespace felis::config {
namespace {

TEST(FindNonText, TextIsText) {
  EXPECT_FALSE(find_non_text(""));
  EXPECT_FALSE(find_non_text("name: walk\n\tduration: 5\r\n"));
  // UTF-8 of two, three and four bytes: é, €, 𝄞 (U+1D11E), and a byte-order mark.
  EXPECT_FALSE(find_non_text("name: caf\xC3\xA9 \xE2\x82\xAC \xF0\x9D\x84\x9E\n"));
  EXPECT_FALSE(find_non_text("\xEF\xBB\xBFname: walk\n"));
}

TEST(FindNonText, ThePngSignatureIsNotText) {
  const auto found = find_non_text(std::string("\x89PNG\r\n\x1A\n", 8));
  ASSERT_TRUE(found);
  EXPECT_EQ(found->mark.line, 1);
  EXPECT_EQ(found->mark.column, 1);
  EXPECT_EQ(found->message, "not a text file: byte 0x89 is not UTF-8 text");
}

TEST(FindNonText, WhereTheFirstBadByteIs) {
  // Line 2, after "ab" and a two-byte é: column 5 (columns count bytes).
  const auto nul = find_non_text(std::string("x: 1\nab\xC3\xA9\0z", 10));
  ASSERT_TRUE(nul);
  EXPECT_EQ(nul->mark.line, 2);
  EXPECT_EQ(nul->mark.column, 5);
  EXPECT_EQ(nul->message, "not a text file: byte 0x00 is a control character");
  // An overlong form (C0 AF for '/'), a surrogate (ED A0 80), a truncated sequence.
  EXPECT_TRUE(find_non_text("a\xC0\xAF"));
  EXPECT_TRUE(find_non_text("a\xED\xA0\x80"));
  EXPECT_TRUE(find_non_text("a\xE2\x82"));
  EXPECT_TRUE(find_non_text("a\xF5\x80\x80\x80"));  // above U+10FFFF
}

TEST(DocumentLoad, ABinaryFileIsNotATextFile) {
  const auto file = std::filesystem::temp_directory_path() / "felis_text_check_test.yaml";
  std::ofstream(file, std::ios::binary) << std::string("name: x\n\xFF\xFE\0\0", 12);
  try {
    Document::load(file);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ":2:1: error: not a text file: byte 0xFF is not UTF-8 text");
    EXPECT_EQ(find_non_text(e.what()), std::nullopt);  // the message itself is text
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace felis::config

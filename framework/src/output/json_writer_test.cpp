// Tests of the JSON writer's string escapes.
#include "output/json_writer.hpp"

#include <gtest/gtest.h>

using rotorlab::JsonWriter;

TEST(JsonWriter, EscapesControlCharactersAndQuotes) {
  EXPECT_EQ(JsonWriter::escape("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}

// Issue 19: invalid UTF-8 in a case's name had been copied into summary.json, which was then not
// valid JSON. Well-formed sequences pass through; every other byte becomes \ufffd.
TEST(JsonWriter, ReplacesBytesThatAreNotUtf8) {
  EXPECT_EQ(JsonWriter::escape("\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x81"), "\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x81\"");
  EXPECT_EQ(JsonWriter::escape("a\xff" "b"), "\"a\\ufffdb\"");
  EXPECT_EQ(JsonWriter::escape("\xc3"), "\"\\ufffd\"");                      // truncated
  EXPECT_EQ(JsonWriter::escape("\xc0\xaf"), "\"\\ufffd\\ufffd\"");           // overlong
  EXPECT_EQ(JsonWriter::escape("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");  // surrogate
  EXPECT_EQ(JsonWriter::escape("\xf4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // > U+10FFFF
}

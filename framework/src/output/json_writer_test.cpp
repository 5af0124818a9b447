// Tests of the JSON writer (nlohmann::ordered_json underneath): string escapes, order, numbers.
#include "output/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using rotorlab::JsonWriter;

TEST(JsonWriter, EscapesControlCharactersAndQuotes) {
  EXPECT_EQ(JsonWriter::escape("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}

// Invalid UTF-8 in a case's name had been copied into summary.json, which was then not valid
// JSON. Well-formed sequences pass through; every byte that starts no well-formed sequence becomes
// U+FFFD (EF BF BD).
TEST(JsonWriter, ReplacesBytesThatAreNotUtf8) {
  const std::string r = "\xef\xbf\xbd";
  EXPECT_EQ(JsonWriter::escape("\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x81"), "\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x81\"");
  EXPECT_EQ(JsonWriter::escape("a\xff" "b"), "\"a" + r + "b\"");
  EXPECT_EQ(JsonWriter::escape("\xc3"), "\"" + r + "\"");  // truncated
}

// Keys keep the order they were written in; doubles read back exactly; non-finite is null.
TEST(JsonWriter, KeepsOrderRoundTripsDoublesAndWritesNonFiniteAsNull) {
  JsonWriter j;
  j.begin_object().value("z", 0.1).value("a", 1.0 / 3.0).value("n", 7L).value("b", true);
  j.value("inf", std::numeric_limits<double>::infinity()).null("x");
  j.begin_array("list").value("", 2.5).begin_object().value("k", "v").end_object().end_array();
  j.begin_object("empty").end_object().end_object();
  EXPECT_EQ(j.str(),
            "{\n  \"z\": 0.1,\n  \"a\": 0.3333333333333333,\n  \"n\": 7,\n  \"b\": true,\n  \"inf\": null,\n"
            "  \"x\": null,\n  \"list\": [\n    2.5,\n    {\n      \"k\": \"v\"\n    }\n  ],\n  \"empty\": {}\n}\n");
  EXPECT_EQ(std::stod("0.3333333333333333"), 1.0 / 3.0);
}

TEST(JsonWriter, AKeyWrittenTwiceInOneObjectIsAnError) {
  JsonWriter j;
  j.begin_object().value("a", 1L);
  EXPECT_THROW(j.value("a", 2L), std::logic_error);
}

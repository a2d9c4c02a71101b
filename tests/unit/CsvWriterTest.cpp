#include "util/Csv.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using catenary::CsvWriter;

TEST(CsvWriter, PlainFieldsAreWrittenAsTheyAre) {
    CsvWriter csv({"wire", "x", "z"});
    csv.field("CW").field(0.1).field(-5.3).endRow();
    EXPECT_EQ(csv.text(), "wire,x,z\nCW,0.1,-5.3\n");
}

TEST(CsvWriter, FieldsWithCommasQuotesOrLineBreaksAreQuotedPerRfc4180) {
    CsvWriter csv;
    csv.field("a,b").field("say \"hi\"").field("two\nlines").field("cr\rlf").field(" padded ").endRow();
    EXPECT_EQ(csv.text(), "\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\",\"cr\rlf\", padded \n");
}

TEST(CsvWriter, NumbersAreTheShortestRoundTripRepresentation) {
    const double values[] = {0.1, 1.0 / 3.0, 1e-300, 16000.0, -0.0, 123456789.125};
    for (double v : values) {
        CsvWriter csv;
        csv.field(v);
        std::string expected;
        catenary::appendNumber(expected, v);
        EXPECT_EQ(csv.text(), expected);
        EXPECT_EQ(std::stod(csv.text()), v);
    }
    CsvWriter csv;
    csv.field(42).field(std::size_t{7}).field(-3).endRow();
    EXPECT_EQ(csv.text(), "42,7,-3\n");
}

TEST(CsvWriter, EmptyFieldsKeepTheirPlace) {
    CsvWriter csv;
    csv.field(1.5).emptyField().field(2.5).endRow();
    csv.emptyField().endRow(); // a row of one empty field is not a blank line
    csv.field("").field("").endRow();
    EXPECT_EQ(csv.text(), "1.5,,2.5\n\"\"\n,\n");
}

TEST(CsvWriter, RawFieldsAreNotQuoted) {
    CsvWriter csv({"t", "u"});
    csv.rawField("0.001").rawField("1.23457e-05").endRow();
    EXPECT_EQ(csv.text(), "t,u\n0.001,1.23457e-05\n");
}

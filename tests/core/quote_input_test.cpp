// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "choreoseg/core/quote_input.h"

using choreoseg::printable_text;
using choreoseg::quote_input;

TEST(QuoteInput, PrintableUtf8PassesThrough) {
    EXPECT_EQ(quote_input("Hüfte -3.5"), "'Hüfte -3.5'");
    EXPECT_EQ(quote_input("踊り"), "'踊り'");
}

TEST(QuoteInput, BytesOutsideUtf8AndControlCharactersAreEscaped) {
    EXPECT_EQ(quote_input("-3.8350\xb1-14.2032"), "'-3.8350\\xb1-14.2032'");
    EXPECT_EQ(quote_input("a\nb\tc\x7f"), "'a\\x0ab\\x09c\\x7f'");
    EXPECT_EQ(quote_input("\xc2\x85"), "'\\xc2\\x85'");          // C1 control (NEL)
    EXPECT_EQ(quote_input("\xed\xa0\x80"), "'\\xed\\xa0\\x80'");  // a UTF-16 surrogate
    EXPECT_EQ(quote_input("\xc0\xaf"), "'\\xc0\\xaf'");          // overlong '/'
    EXPECT_EQ(quote_input("\xe2\x82"), "'\\xe2\\x82'");          // cut short
    EXPECT_EQ(quote_input("back\\slash"), "'back\\\\slash'");
}

TEST(QuoteInput, LongInputIsCutByCharactersNotBytes) {
    const std::string long_text(100, 'x');
    EXPECT_EQ(quote_input(long_text), "'" + std::string(40, 'x') + "...'");
    std::string umlauts;
    for (int i = 0; i < 50; ++i) umlauts += "ü";
    const std::string q = quote_input(umlauts, 3);
    EXPECT_EQ(q, "'üüü...'");
    EXPECT_EQ(printable_text("abc", 3), "abc");
}

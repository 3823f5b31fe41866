// Numbers in text, one rule for model files, CSV matrices and command-line options: decimal notation (an
// optional sign, digits with an optional point, an optional exponent), the whole text (blanks around it
// aside), a finite value. Refused: hexadecimal (0x1p3, 0x10), nan, inf, other characters after the number, an
// embedded NUL byte, an empty text; for integers also a point or an exponent. Integers are decimal: 010 is 10
// (C's strtol with base 0 reads 8).
#pragma once

#include <string_view>

namespace whirl {

bool parseReal(std::string_view text, double& v);
bool parseInteger(std::string_view text, long long& v);

}  // namespace whirl

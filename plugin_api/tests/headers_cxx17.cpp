// The same checks as headers_c11.c, compiled as C++17: the ABI headers must read the same in both languages.
#include "headers_c11.c"

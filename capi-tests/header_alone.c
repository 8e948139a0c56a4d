/* The header compiles on its own (twice: the include guard) as C99 and C++17. */
#include <oxvdb.h>
#include <oxvdb.h>

/*
** version.c: the library's version (ff.h), for programs that link it.
*/
#include "ff.h"

const char *ff_version(void)
{
    return FF_VERSION_STRING;
}

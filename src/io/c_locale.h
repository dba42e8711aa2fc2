/*
** c_locale.h: numbers read and written as the file formats spell them,
** whatever locale the program that links the library has chosen.
**
** strtod, strtof and printf's %g follow LC_NUMERIC: a host program that
** calls setlocale(LC_ALL, "de_DE.UTF-8") would otherwise make the .3d
** reader refuse "0.015625" and the writer print "-1,5" (doc/matching.md,
** "The same bytes everywhere"). A reader or writer switches its own thread
** to the "C" locale for the duration of the call (POSIX uselocale: other
** threads are not touched) and back again.
*/
#ifndef FF_C_LOCALE_H
#define FF_C_LOCALE_H

#include <locale.h>

typedef struct ff__c_locale {
    locale_t c, previous;
} ff__c_locale;

/* From here on this thread reads and prints numbers in the "C" locale. */
void ff__c_locale_enter(ff__c_locale *s);
/* Back to the locale the thread had before ff__c_locale_enter. */
void ff__c_locale_leave(ff__c_locale *s);

#endif

/*
** c_locale.c: see c_locale.h.
*/
#define _POSIX_C_SOURCE 200809L
#include "c_locale.h"

void ff__c_locale_enter(ff__c_locale *s)
{
    /* "C" always exists; only a lack of memory can refuse it, and then the
    ** thread's locale is left as it is (numbers as before). */
    s->c = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    s->previous = s->c ? uselocale(s->c) : (locale_t)0;
}

void ff__c_locale_leave(ff__c_locale *s)
{
    if (!s->c) return;
    uselocale(s->previous);
    freelocale(s->c);
}

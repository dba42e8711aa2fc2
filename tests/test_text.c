/*
** test_text.c: the text module every reader shares (src/io/text.h): lines
** with LF and CR-LF ends, blank lines passed over, and each kind of token
** and string a number reader meets.
*/
#include <limits.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "io/text.h"

static void test_lines(void **state)
{
    (void)state;
    const char data[] = "one\r\ntwo\n\n  \t\nlast";
    ff__lines r = ff__lines_of(data, sizeof data - 1);
    const char *b, *e;
    assert_true(ff__line_next(&r, &b, &e));
    assert_int_equal(e - b, 3);
    assert_memory_equal(b, "one", 3);                  /* the CR is not part of it */
    assert_int_equal(r.line, 1);
    assert_true(ff__line_next_filled(&r, &b, &e));
    assert_memory_equal(b, "two", 3);
    assert_true(ff__line_next_filled(&r, &b, &e));     /* lines 3 and 4 are blank */
    assert_memory_equal(b, "last", 4);
    assert_int_equal(e - b, 4);
    assert_int_equal(r.line, 5);
    assert_false(ff__line_next(&r, &b, &e));
    ff__lines empty = ff__lines_of("", 0);
    assert_false(ff__line_next(&empty, &b, &e));
}

static ff__number tok_double(const char *s, double *v) { return ff__token_double(s, strlen(s), v); }
static ff__number tok_float(const char *s, float *v) { return ff__token_float(s, strlen(s), v); }

static void test_tokens(void **state)
{
    (void)state;
    double d = -1;
    float f = -1;
    assert_int_equal(tok_double("0.015625", &d), FF__NUMBER_OK);
    assert_true(d == 0.015625);
    assert_int_equal(tok_double("-1.5e3", &d), FF__NUMBER_OK);
    assert_true(d == -1500);
    assert_int_equal(tok_double("1,5", &d), FF__NUMBER_NOT);
    assert_int_equal(tok_double("1.5x", &d), FF__NUMBER_NOT);
    assert_int_equal(tok_double("", &d), FF__NUMBER_NOT);
    assert_int_equal(tok_double("nan", &d), FF__NUMBER_INFINITE);
    assert_int_equal(tok_double("-inf", &d), FF__NUMBER_INFINITE);
    assert_int_equal(tok_double("1e39", &d), FF__NUMBER_OVERFLOW);     /* a double, not a float */
    assert_int_equal(tok_double("1e400", &d), FF__NUMBER_OVERFLOW);
    assert_int_equal(tok_double("1e-400", &d), FF__NUMBER_UNDERFLOW);
    assert_true(d == 0);
    char longer[80];
    memset(longer, '1', sizeof longer - 1);
    longer[sizeof longer - 1] = '\0';
    assert_int_equal(tok_double(longer, &d), FF__NUMBER_TOO_LONG);
    assert_int_equal(ff__token_double("1\0" "2", 3, &d), FF__NUMBER_NUL);
    /* A float is read from the text once: strtof, not a double rounded. */
    assert_int_equal(tok_float("0.1", &f), FF__NUMBER_OK);
    assert_true(f == 0.1f);
    assert_int_equal(tok_float("1e39", &f), FF__NUMBER_OVERFLOW);
    unsigned long w = 0;
    assert_int_equal(ff__token_whole("32", 2, &w), FF__NUMBER_OK);
    assert_int_equal(w, 32);
    assert_int_equal(ff__token_whole("+3", 2, &w), FF__NUMBER_NOT);
    assert_int_equal(ff__token_whole("3.0", 3, &w), FF__NUMBER_NOT);
}

static void test_strings(void **state)
{
    (void)state;
    double d = 0;
    assert_int_equal(ff__string_double("2.5 \t", 1, &d), FF__NUMBER_OK);
    assert_true(d == 2.5);
    assert_int_equal(ff__string_double("2.5 ", 0, &d), FF__NUMBER_NOT);
    assert_int_equal(ff__string_double("", 1, &d), FF__NUMBER_NOT);
    assert_int_equal(ff__string_double("-1e400", 0, &d), FF__NUMBER_OVERFLOW);
    assert_true(d < 0);                 /* the sign is kept for the caller's message */
    long v = 0;
    assert_int_equal(ff__string_long("12", 1, 12, &v), FF__NUMBER_OK);
    assert_int_equal(v, 12);
    assert_int_equal(ff__string_long("13", 1, 12, &v), FF__NUMBER_OVERFLOW);
    assert_int_equal(ff__string_long("99999999999999999999999", LONG_MIN, LONG_MAX, &v),
                     FF__NUMBER_OVERFLOW);
    assert_int_equal(ff__string_long("1x", 1, 12, &v), FF__NUMBER_NOT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lines),
        cmocka_unit_test(test_tokens),
        cmocka_unit_test(test_strings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
** test_workers.c: the thread pool (src/pipeline/workers.h). Every item of a
** job runs exactly once, whatever the pool; no more threads run items at
** once than the processors the pool was given; with one processor, the
** caller runs everything.
*/
#define _POSIX_C_SOURCE 200809L
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <pthread.h>
#include <stdatomic.h>
#include <string.h>
#include <time.h>

#include "pipeline/workers.h"

#define MAX_ITEMS 512

/* What a job records: how often each item ran, on which thread, and the
** most threads seen inside the job function at once. */
typedef struct record {
    atomic_int runs[MAX_ITEMS];
    atomic_int on_caller[MAX_ITEMS];
    atomic_int inside, most_inside;
    pthread_t caller;
    long pause_ns;              /* each item sleeps this long */
} record;

static void record_init(record *r, long pause_ns)
{
    for (int i = 0; i < MAX_ITEMS; i++) {
        atomic_init(&r->runs[i], 0);
        atomic_init(&r->on_caller[i], 0);
    }
    atomic_init(&r->inside, 0);
    atomic_init(&r->most_inside, 0);
    r->caller = pthread_self();
    r->pause_ns = pause_ns;
}

static void item(void *ctx, int i)
{
    record *r = ctx;
    const int now = atomic_fetch_add(&r->inside, 1) + 1;
    int most = atomic_load(&r->most_inside);
    while (now > most && !atomic_compare_exchange_weak(&r->most_inside, &most, now)) {
    }
    atomic_fetch_add(&r->runs[i], 1);
    if (pthread_equal(pthread_self(), r->caller)) atomic_fetch_add(&r->on_caller[i], 1);
    if (r->pause_ns) {
        /* Asleep inside the item: another thread gets a processor even on
        ** a machine with one, so a missing limit shows. */
        const struct timespec t = { 0, r->pause_ns };
        nanosleep(&t, NULL);
    }
    atomic_fetch_sub(&r->inside, 1);
}

static void assert_each_once(record *r, int items)
{
    for (int i = 0; i < items; i++) assert_int_equal(atomic_load(&r->runs[i]), 1);
    for (int i = items; i < MAX_ITEMS; i++) assert_int_equal(atomic_load(&r->runs[i]), 0);
}

static int on_caller(record *r, int items)
{
    int n = 0;
    for (int i = 0; i < items; i++) n += atomic_load(&r->on_caller[i]);
    return n;
}

/* Jobs of 0 to MAX_ITEMS items, caller's and background, on pools of
** several sizes and processor counts: each item exactly once. */
static void test_every_item_once(void **state)
{
    (void)state;
    static const int pools[][2] = { { 1, 2 }, { 3, 2 }, { 8, 2 }, { 3, 1 }, { 2, 8 } };
    static const int sizes[] = { 0, 1, 2, 7, 64, MAX_ITEMS };
    static record a, b;
    for (size_t p = 0; p < sizeof pools / sizeof pools[0]; p++) {
        ff_workers *w = ff__workers_create(pools[p][0], pools[p][1]);
        assert_non_null(w);
        for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
            const int n = sizes[s];
            record_init(&a, 0);
            ff__workers_run(w, item, &a, n);
            assert_each_once(&a, n);
            /* A background job drawn while the caller runs a job of its own. */
            record_init(&a, 0);
            record_init(&b, 0);
            ff__workers_start(w, item, &a, n);
            ff__workers_run(w, item, &b, MAX_ITEMS - n);
            ff__workers_wait(w);
            assert_each_once(&a, n);
            assert_each_once(&b, MAX_ITEMS - n);
        }
        ff__workers_destroy(w);
    }
    assert_null(ff__workers_create(0, 2));
}

/* A pool of `threads` threads given `processors` runs a job of `items`
** sleeping items, in the background (then waited for) or the caller's own;
** each item runs once. */
static void run_on_pool(int threads, int processors, int background, int items, record *r)
{
    ff_workers *w = ff__workers_create(threads, processors);
    assert_non_null(w);
    record_init(r, 100000);
    if (background) {
        ff__workers_start(w, item, r, items);
        ff__workers_wait(w);
    } else {
        ff__workers_run(w, item, r, items);
    }
    assert_each_once(r, items);
    ff__workers_destroy(w);
}

/* With one processor the caller is the only thread awake while it works,
** so it runs every item itself, of its own jobs and of background ones. */
static void test_one_processor_caller_alone(void **state)
{
    (void)state;
    static record r;
    for (int background = 0; background <= 1; background++) {
        run_on_pool(3, 1, background, 40, &r);
        assert_int_equal(on_caller(&r, 40), 40);
        assert_int_equal(atomic_load(&r.most_inside), 1);
    }
}

/* A pool of 4 threads given 2 processors: in one job, never more than 2
** threads inside the item function at once (items sleep, so without the
** limit all 5 would be); and the pool does take part. Given 8, all 5. */
static void test_processors_limit(void **state)
{
    (void)state;
    static record r;
    run_on_pool(4, 2, 0, 500, &r);
    assert_int_equal(atomic_load(&r.most_inside), 2);
    assert_true(on_caller(&r, 500) < 500);
    run_on_pool(4, 8, 0, 500, &r);
    assert_int_equal(atomic_load(&r.most_inside), 5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_item_once),
        cmocka_unit_test(test_one_processor_caller_alone),
        cmocka_unit_test(test_processors_limit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

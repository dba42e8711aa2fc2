/*
** interrupt.c: see interrupt.h.
*/
#define _POSIX_C_SOURCE 200809L
#include "interrupt.h"

#include <signal.h>
#include <string.h>

/* The one piece of mutable state a signal handler can reach: the first
** signal caught. */
static volatile sig_atomic_t caught = 0;

static void note(int sig)
{
    if (!caught) caught = sig;
}

static const struct { int sig; const char *name; } endings[] = {
    { SIGINT, "SIGINT" },   { SIGTERM, "SIGTERM" },     { SIGHUP, "SIGHUP" },
    { SIGQUIT, "SIGQUIT" }, { SIGUSR1, "SIGUSR1" },     { SIGUSR2, "SIGUSR2" },
    { SIGALRM, "SIGALRM" }, { SIGVTALRM, "SIGVTALRM" }, { SIGPROF, "SIGPROF" },
    { SIGXCPU, "SIGXCPU" }, { SIGXFSZ, "SIGXFSZ" },
};

void cli_catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = note;
    /* No SA_RESTART: a write blocked on a pipe or FIFO that nobody reads
    ** returns (EINTR) instead of waiting on; the program then sees that it
    ** was interrupted and stops (reads of files retry on EINTR). */
    sa.sa_flags = 0;
    sigfillset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof endings / sizeof endings[0]; i++)
        sigaction(endings[i].sig, &sa, NULL);
    struct sigaction ignore;
    memset(&ignore, 0, sizeof ignore);
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, NULL);
}

int cli_interrupted(void)
{
    return caught;
}

const char *cli_signal_name(int sig)
{
    for (size_t i = 0; i < sizeof endings / sizeof endings[0]; i++)
        if (endings[i].sig == sig) return endings[i].name;
    return "a signal";
}

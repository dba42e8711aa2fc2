/*
** interrupt.h: the programs' answer to a signal that would end them.
**
** A signal's default action ends a process at once, wherever it is: in the
** middle of writing a frame, with its temporary file left beside the
** target. So every signal whose default is to end the process, and that
** can be caught, is caught instead: the handler only notes it (a second one
** too, rather than killing), a system call it interrupts returns (a write
** blocked on a pipe nobody reads included), and the program stops at its
** next safe point: it writes no
** frame that was interrupted and leaves no temporary file, then exits with
** 128 + the signal's number (130 for Ctrl-C), as a shell reports a process
** a signal ended. SIGPIPE is ignored: a write to a closed pipe then fails
** with EPIPE, reported like any failed write. SIGKILL and SIGSTOP cannot
** be caught.
*/
#ifndef FF_CLI_INTERRUPT_H
#define FF_CLI_INTERRUPT_H

/* Installs the handlers (once, at the start of main). */
void cli_catch_signals(void);

/* The signal that arrived first, or 0. */
int cli_interrupted(void);

/* Its name ("SIGINT"), for messages. */
const char *cli_signal_name(int sig);

#endif

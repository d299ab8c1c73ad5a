/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_error.c: the error handler and status strings

The default handler keeps the last message in thread-local storage, so a caller (the command
line, a test) can print or assert it; it never aborts. Threads: the last message is per thread;
an installed handler is one for the process and is called from whichever thread reports.
*/
#include "vehl_error.h"
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>

static _Thread_local char last_msg[1024];
/* the handler is process-wide (one for all threads, like GSL's): an atomic pointer, so that
   setting it while other threads report errors is defined; the message is per thread */
static vehl_error_handler_t *_Atomic handler; /* NULL (static storage) */

static void default_handler(const char *reason, const char *file, int line, int status)
{
  (void)file; (void)line; (void)status;
  snprintf(last_msg, sizeof last_msg, "%s", reason);
}

vehl_error_handler_t *vehl_set_error_handler(vehl_error_handler_t *h)
{
  return atomic_exchange(&handler, h);
}

const char *vehl_last_error(void) { return last_msg; }
void vehl_clear_error(void) { last_msg[0] = '\0'; }

void vehl_error(const char *reason, const char *file, int line, int status)
{
  default_handler(reason, file, line, status);
  vehl_error_handler_t *h = atomic_load(&handler);
  if (h) h(reason, file, line, status);
}

void vehl_errorf(const char *file, int line, int status, const char *fmt, ...)
{
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  vehl_error(buf, file, line, status);
}

const char *vehl_strerror(int status)
{
  switch (status) {
  case VEHL_SUCCESS: return "success";
  case VEHL_EMAXITER: return "iteration limit reached before the tolerance";
  case VEHL_ESTALL: return "no progress (line search or continuation stalled)";
  case VEHL_ENOFILM: return "the film cannot carry the load (minimum film below the model's validity)";
  case VEHL_ECONTACT: return "no admissible dry contact";
  case VEHL_CONTINUE: return "not converged yet";
  case VEHL_EOUTOFMODEL: return "outside the model (eccentricity or deformation too large, or a contact the grid does not resolve)";
  case VEHL_EDIVERGE: return "the iteration diverged";
  case VEHL_EINVAL: return "invalid argument";
  case VEHL_ENOMEM: return "out of memory";
  case VEHL_EIO: return "input/output error";
  case VEHL_ESING: return "singular linear system";
  case VEHL_EFAILED: return "failure";
  default: return "unknown status";
  }
}

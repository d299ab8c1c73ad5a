/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_error: status codes and the error handler

GSL-style: every library function returns an `int` status. 0 is success, a positive code
means "stopped for this reason" (the answer is not a result), a negative code is a failure
(bad input, no memory, I/O). Errors go through `VEHL_ERROR`, which records file and line and
calls a replaceable handler; the library never calls `exit()`.
*/
#ifndef VEHL_ERROR_H
#define VEHL_ERROR_H

enum {
  VEHL_SUCCESS = 0,
  VEHL_EMAXITER = 1,   /* stopped: iteration limit reached before the tolerance */
  VEHL_ESTALL = 2,     /* stopped: the line search / continuation could not make progress */
  VEHL_ENOFILM = 3,    /* stopped: the film cannot carry the load (film collapse towards
                          contact, below the lubrication model's validity) */
  VEHL_ECONTACT = 4,   /* stopped: dry mode found no admissible contact */
  VEHL_EOUTOFMODEL = 5,/* stopped: eccentricity or deformation outside the small-gap model, or
                          a dry contact the grid does not resolve (or with a negative gap) */
  VEHL_EDIVERGE = 6,   /* stopped: the iteration diverged (fixed point) */
  VEHL_CONTINUE = 7,   /* not converged yet (returned by the test functions) */
  VEHL_EINVAL = -1,    /* invalid argument */
  VEHL_ENOMEM = -2,    /* allocation failed */
  VEHL_EIO = -3,       /* file input/output failed */
  VEHL_ESING = -4,     /* singular linear system */
  VEHL_EFAILED = -5    /* generic failure */
};

typedef void vehl_error_handler_t(const char *reason, const char *file, int line, int status);

/* Install a handler; returns the previous one. NULL restores the default (records only). The
   handler is process-wide and may be called from any thread that reports an error; the message
   of vehl_last_error() is the calling thread's own. */
vehl_error_handler_t *vehl_set_error_handler(vehl_error_handler_t *h);
/* The default handler stores the message; this returns the last one ("" if none). */
const char *vehl_last_error(void);
void vehl_clear_error(void);
const char *vehl_strerror(int status);
void vehl_error(const char *reason, const char *file, int line, int status);
/* printf-style variant used by parameter validation */
void vehl_errorf(const char *file, int line, int status, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#define VEHL_ERROR(reason, status) \
  do { vehl_error((reason), __FILE__, __LINE__, (status)); return (status); } while (0)
#define VEHL_ERRORF(status, ...) \
  do { vehl_errorf(__FILE__, __LINE__, (status), __VA_ARGS__); return (status); } while (0)

#endif

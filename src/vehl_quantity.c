/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_quantity.c: the table of reported quantities, expanded from VEHL_QUANTITIES
*/
#include "vehl_quantity.h"
#include <string.h>

#define VEHL_Q_ROW_(ID, nm, member, un, sc, fl, key, disp, sig, mean)                          \
  [VEHL_Q_##ID] = {.name = nm, .unit = un, .meaning = mean,                                    \
                   .offset = offsetof(vehl_result, member), .scale = sc, .flags = fl,          \
                   .macro = key, .display = disp, .digits = sig},
const vehl_quantity vehl_quantities[VEHL_NQ] = {VEHL_QUANTITIES(VEHL_Q_ROW_)};
#undef VEHL_Q_ROW_

double vehl_quantity_get(const vehl_result *r, int q)
{
  double v;
  memcpy(&v, (const char *)r + vehl_quantities[q].offset, sizeof v);
  return v;
}

int vehl_quantity_find(const char *name)
{
  for (int q = 0; q < VEHL_NQ; q++)
    if (!strcmp(vehl_quantities[q].name, name)) return q;
  return -1;
}

/* registry.c: the test groups of `make check` */
#include "check.h"
void test_rigid(void);
const test_entry vehl_tests[] = {
  {"rigid", test_rigid},
  {0, 0}
};

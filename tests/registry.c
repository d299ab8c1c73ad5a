/* registry.c: the test groups of `make check` */
#include "check.h"
void test_rigid(void);
void test_dry(void);
void test_ehl(void);
void test_ve(void);
void test_methods(void);
void test_operator(void);
void test_reynolds(void);
void test_digitised(void);
void test_regression(void);
void test_cli(void), test_install(void);
void test_badinput(void);
const test_entry vehl_tests[] = {
  {"operator", test_operator},
  {"reynolds", test_reynolds},
  {"rigid", test_rigid},
  {"dry", test_dry},
  {"ehl", test_ehl},
  {"ve", test_ve},
  {"methods", test_methods},
  {"digitised", test_digitised},
  {"regression", test_regression},
  {"cli", test_cli},
  {"badinput", test_badinput},
  {"install", test_install},
  {0, 0}
};

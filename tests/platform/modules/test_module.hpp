#pragma once
// The table of the module the module loader's tests open (test_module.cpp), one type for the
// module and the tests: its entry is called through a pointer to a function returning it.

extern "C" {
struct HillrayTestModule {
  unsigned abi;
  int (*answer)();
};
}

// Calls a function no library defines, so dlopen(RTLD_NOW) fails.
#include <grasp/plugin_api.h>

extern "C" int grasp_test_function_that_does_not_exist(void);

extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) {
    return grasp_test_function_that_does_not_exist() ? nullptr : nullptr;
}

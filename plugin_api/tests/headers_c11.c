/* Compiles every ABI header as C11 and checks the version rule; the frozen layouts are checked by the headers'
 * own static assertions. */
#include <grasp/plugin_api.h>

#include <stdio.h>

int main(void) {
    const grasp_abi_version host = GRASP_ABI_VERSION_INIT;
    const grasp_abi_version older_minor = {GRASP_ABI_VERSION_MAJOR, 0, 7};
    const grasp_abi_version newer_minor = {GRASP_ABI_VERSION_MAJOR, GRASP_ABI_VERSION_MINOR + 1, 0};
    const grasp_abi_version other_major = {GRASP_ABI_VERSION_MAJOR + 1, 0, 0};
    int failures = 0;
    failures += !grasp_abi_is_compatible(host, host);
    failures += !grasp_abi_is_compatible(host, older_minor);
    failures += grasp_abi_is_compatible(host, newer_minor);
    failures += grasp_abi_is_compatible(host, other_major);
    failures += grasp_kind_name(GRASP_KIND_SCORING)[0] != 's';
    failures += grasp_status_name(GRASP_ERROR_TIMEOUT)[0] != 't';
    if (failures) fprintf(stderr, "%d version-rule checks failed\n", failures);
    return failures;
}

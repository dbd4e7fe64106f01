/* The firmware host tests' one check: counts checks and failures, names the failed line. C99, so
 * a board's toolchain runs the suites too. Include once per test program. */
#ifndef ZMP_CHECK_H
#define ZMP_CHECK_H

#include <stdio.h>
#include <stdlib.h>

static int failures = 0;
static int checks = 0;

#define CHECK(cond)                                                                                \
    do {                                                                                           \
        ++checks;                                                                                  \
        if (!(cond)) {                                                                             \
            ++failures;                                                                            \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);               \
        }                                                                                          \
    } while (0)

/* main()'s end: the counts, and the exit status. */
static int check_summary(void) {
    printf("%d checks, %d failures\n", checks, failures);
    return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

#endif /* ZMP_CHECK_H */

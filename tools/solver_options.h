/* Command-line names of the arm solvers and body-forward estimators, shared by
 * embody-demo and embody-bench. */
#ifndef EMBODY_TOOLS_SOLVER_OPTIONS_H
#define EMBODY_TOOLS_SOLVER_OPTIONS_H

#include "embody/avatar.h"

const char *ebt_solver_name(eb_arm_solver_kind kind);
const char *ebt_estimator_name(eb_forward_kind kind);

/* Reads `--solver NAME` or `--estimator NAME` at argv[i] into `config`.
 * Returns the number of arguments used (2), 0 if argv[i] is neither, or -1
 * after printing an error for an unknown name or a missing value. */
int ebt_parse_solver_option(int argc, char **argv, int i, eb_config *config);

#endif

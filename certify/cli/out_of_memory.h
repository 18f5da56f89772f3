// SPDX-License-Identifier: AGPL-3.0-or-later
// Running out of memory inside exact arithmetic (review of issue 14): GMP and FLINT abort the
// process when an allocation fails ("GNU MP: Cannot allocate memory", exit 134, a crash), and
// GMP's manual says their allocation functions may not return on failure nor throw. So
// bzg-certify gives them allocation functions that, on failure, say so in one line and end the
// process with the given code (3: a resource limit, as std::bad_alloc elsewhere). Nothing has
// been written then: the report is written only at the end.
#pragma once

namespace bzg::certify {

// GMP's (mp_set_memory_functions) and FLINT's (__flint_set_memory_functions) allocation
// functions become malloc, realloc and free that print "PROGRAM: out of memory" on stderr and
// _exit(exit_code) when an allocation fails. Call it first thing in main(), before any
// number is made.
void exit_when_arithmetic_runs_out_of_memory(const char* program, int exit_code);

}  // namespace bzg::certify

// SPDX-License-Identifier: AGPL-3.0-or-later
// Running out of memory (review of issue 14): GMP aborts the process when an allocation fails
// ("GNU MP: Cannot allocate memory", exit 134, a crash), and GMP's manual says its allocation
// functions may neither return on failure nor throw; and when the very
// first allocations fail, libstdc++ cannot even allocate the std::bad_alloc it would throw
// (std::terminate, exit 134). So bzg-certify gives GMP and operator new (a new-handler)
// allocation functions that, on failure, say so in one line and end the process with the
// given code (3: a resource limit). Nothing has been written then: the report is written only
// at the end, in one piece.
#pragma once

namespace bzg::certify {

// GMP's allocation functions (mp_set_memory_functions) become malloc, realloc and free that
// print "PROGRAM: out of memory" on stderr and _exit(exit_code) when an allocation fails, and
// operator new does the same
// (std::set_new_handler; a std::nothrow new that could have fallen back, as the buffer of
// std::inplace_merge, ends the process too). Allocates nothing itself. Call it first thing in
// main(), before any number is made and any thread starts.
void exit_when_out_of_memory(const char* program, int exit_code);

}  // namespace bzg::certify

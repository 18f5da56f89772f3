// SPDX-License-Identifier: AGPL-3.0-or-later
// The process's heap for bzg-certify (issue 14: the whole process on a 3 MB mesh spent a
// fifth of its time touching fresh memory, one 4 KiB page at a time; fresh_memory.h).
#pragma once

namespace bzg::certify {

// With glibc (2.33 or later) on Linux: blocks up to 32 MB come from the main heap, which grows
// in steps of 64 MB, and the heap grown so far is advised to use transparent huge pages
// (madvise MADV_HUGEPAGE; a no-op where the kernel has them off). Much what glibc's tunables
// glibc.malloc.hugetlb=1, top_pad and mmap_threshold do, set from inside the process.
// Nothing of that when the user set malloc's tunables (GLIBC_TUNABLES glibc.malloc.*,
// MALLOC_TOP_PAD_, MALLOC_MMAP_THRESHOLD_, MALLOC_ARENA_MAX), or when the heap could not be
// grown (glibc's defaults are then restored). When the address space or data segment is
// limited (ulimit -v, -d), instead: no pad (it would take the headroom small inputs need), and
// one malloc arena for all threads, since each further arena reserves 64 MiB of address space
// and which threads make one depends on scheduling: whether a mesh fits a limit then no longer
// changes from run to run. Elsewhere, nothing. Call it first thing in main(), before any thread
// starts.
void prepare_heap();

}  // namespace bzg::certify

// prismesh — memory of the executables on transparent huge pages (apps/huge_pages.cpp).
#pragma once

// Runs the program again, once, with glibc's malloc backing its memory by transparent huge
// pages (the tunable glibc.malloc.hugetlb=1, which glibc reads only at start-up). Returns (and
// the program runs on as it is) if the tunable is already set, by an earlier pass or by the
// user, or if the program cannot be executed again. The environment carries the setting to
// the processes the program starts (TetGen's worker).
void exec_with_huge_page_malloc(char** argv);

// Transparent huge pages for the program's heap. An analysis touches some hundred megabytes of
// fresh memory, and on a virtual machine a fault per 4 kB page is costly (SCAPE mesh001, one
// thread: `analyze` 1.04 s with 4 kB pages, 0.73 s with huge pages; loading its saved analysis
// 0.16 s and 0.07 s; a `map` on 2 threads 5% faster). glibc (2.35 and later) puts its
// heap on huge pages when the tunable glibc.malloc.hugetlb=1 is set, but reads its tunables at
// start-up only: the program starts itself again, once, with the tunable added. Nothing it
// computes depends on the pages. SYMAXIS_NO_HUGE_PAGES (set to anything) turns this off, for
// tools that follow a process poorly across exec.

#ifndef SYMAXIS_HUGE_PAGES_H
#define SYMAXIS_HUGE_PAGES_H

#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace symaxis {

/// Starts the program again with glibc's heap on transparent huge pages, unless that is done,
/// turned off, or not possible (then it returns and the program goes on as it is).
inline void use_huge_pages(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))
  if (std::getenv("SYMAXIS_NO_HUGE_PAGES") != nullptr)
    return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr)
    return; // set by the user, or by this function before the exec
  const std::string value =
    tunables != nullptr && *tunables != '\0' ? std::string(tunables) + ":glibc.malloc.hugetlb=1" : "glibc.malloc.hugetlb=1";
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
    return;
  ::execv("/proc/self/exe", argv); // returns only on failure: go on with 4 kB pages
  ::unsetenv("GLIBC_TUNABLES");
  if (tunables != nullptr)
    ::setenv("GLIBC_TUNABLES", tunables, 1);
#else
  (void)argv;
#endif
}

} // namespace symaxis

#endif // SYMAXIS_HUGE_PAGES_H

// FINEPLAN_SANITIZED: defined when this test is built with AddressSanitizer
// (GCC's __SANITIZE_ADDRESS__ or clang's __has_feature), for the suites that
// run fewer draws or fixtures there.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define FINEPLAN_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FINEPLAN_SANITIZED 1
#endif
#endif

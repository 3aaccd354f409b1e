// Test support: whether this build runs under AddressSanitizer, whose shadow memory needs
// terabytes of address space, so that no address-space limit (RLIMIT_AS, ulimit -v) can be set
// on it or on the programs built alike.
#pragma once

namespace raykit_test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool address_sanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool address_sanitizer = true;
#else
inline constexpr bool address_sanitizer = false;
#endif
#else
inline constexpr bool address_sanitizer = false;
#endif

}  // namespace raykit_test

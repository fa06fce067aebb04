#pragma once
/// True in a sanitized build (scripts/test-sanitized.sh). Tests of volume (a thousand random
/// missions, two hundred fields) run a tenth of their cases there: the sanitizers look for memory
/// errors and undefined behaviour, which the first cases exercise on the same code paths, at
/// 10-30 times the cost; the full volume runs in the ordinary build.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// `cases` in the ordinary build, a tenth of them (at least one) in a sanitized one.
inline constexpr int volumeCases(int cases) {
  return kSanitizedBuild ? (cases / 10 > 0 ? cases / 10 : 1) : cases;
}

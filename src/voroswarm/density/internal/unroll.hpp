#pragma once
// VOROSWARM_UNROLL(n): fully unroll the next loop in optimised builds. The degree-templated
// kernels unroll into thousands of instructions; under the address and undefined-behaviour
// sanitizers every one of them is instrumented, and the compile runs for tens of minutes. Those
// builds check behaviour, not speed, so there the loops stay rolled (same arithmetic, same order).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
#define VOROSWARM_UNROLL(n)
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define VOROSWARM_UNROLL(n)
#endif
#endif
#ifndef VOROSWARM_UNROLL
#define VOROSWARM_UNROLL_PRAGMA(text) _Pragma(#text)
#define VOROSWARM_UNROLL(n) VOROSWARM_UNROLL_PRAGMA(GCC unroll n)
#endif

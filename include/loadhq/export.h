/* loadhq — what libloadhq exports, and C linkage for C++ callers.
 *
 * The library is compiled with -fvisibility=hidden: a symbol is exported
 * from libloadhq.so only when a public header declares it between
 * LHQ_BEGIN_DECLS and LHQ_END_DECLS.  Helpers declared in src/ (the YAML
 * reader's lhq_yr_*, the file helpers, lhq_fcs_read) therefore stay private
 * to the library and can change without breaking a program linked to it.
 * Every public header brackets its declarations, after its #includes, with
 * the pair.
 */
#ifndef LOADHQ_EXPORT_H
#define LOADHQ_EXPORT_H

#if defined(__GNUC__) || defined(__clang__)
#define LHQ_VISIBILITY_PUSH_ _Pragma("GCC visibility push(default)")
#define LHQ_VISIBILITY_POP_ _Pragma("GCC visibility pop")
#else
#define LHQ_VISIBILITY_PUSH_
#define LHQ_VISIBILITY_POP_
#endif

#ifdef __cplusplus
#define LHQ_BEGIN_DECLS extern "C" { LHQ_VISIBILITY_PUSH_
#define LHQ_END_DECLS LHQ_VISIBILITY_POP_ }
#else
#define LHQ_BEGIN_DECLS LHQ_VISIBILITY_PUSH_
#define LHQ_END_DECLS LHQ_VISIBILITY_POP_
#endif

#endif

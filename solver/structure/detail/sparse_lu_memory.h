// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the memory functions SuiteSparse (UMFPACK, the tangent's LU) allocates through.
//
// UMFPACK allocates its numeric factorisation afresh at every factorisation and frees it at the
// next. Through the C library those large blocks go back to the system and come back as fresh
// pages, whose faults and zeroing cost more than the factorisation itself (a 40 x 40 grid's
// coupled step: 175-182 ms against 61-63 ms with the blocks kept; docs/theory.md §5, "The
// tangent's factorisation"). These functions keep a few freed large blocks for reuse, up to a
// stated budget, and hand everything else to the C library.
#pragma once
#include <cstddef>

namespace telltale::structure::detail {

/// Blocks of at least this many bytes are kept for reuse when freed.
inline constexpr std::size_t kKeptBlockMinBytes = std::size_t{1} << 20;
/// At most this many bytes of freed blocks are kept (the rest go back to the system).
inline constexpr std::size_t kKeptBlocksMaxBytes = std::size_t{256} << 20;
/// A kept block is reused for a request of at least this fraction of its size.
inline constexpr double kKeptBlockMinFill = 0.5;

void* sparse_lu_malloc(std::size_t bytes);
void* sparse_lu_calloc(std::size_t count, std::size_t size);
void* sparse_lu_realloc(void* p, std::size_t bytes);
void sparse_lu_free(void* p);

/// The bytes of freed blocks kept now (for tests).
std::size_t sparse_lu_kept_bytes();
/// Gives every kept block back to the C library.
void sparse_lu_release_kept();

/// Points SuiteSparse's memory functions at the above, once per process (thread-safe).
void use_sparse_lu_memory();

}  // namespace telltale::structure::detail

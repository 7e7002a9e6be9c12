// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/detail/sparse_lu_memory.h"

#include <SuiteSparse_config.h>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <vector>

namespace telltale::structure::detail {
namespace {

// Each block starts with a header holding its usable size; the header is a multiple of the
// C library's alignment, so the caller's pointer keeps malloc's alignment.
constexpr std::size_t kHeader = alignof(std::max_align_t) >= 16 ? alignof(std::max_align_t) : 16;

std::size_t& capacity_of(void* user) {
  return *reinterpret_cast<std::size_t*>(static_cast<char*>(user) - kHeader);
}

struct Kept {
  std::mutex mutex;
  std::vector<void*> blocks;  // user pointers of freed large blocks
  std::size_t bytes = 0;
};
Kept& kept() {
  static Kept* k = new Kept;  // never destroyed: SuiteSparse may free after static destructors
  return *k;
}

void* fresh(std::size_t bytes) {
  if (bytes > std::numeric_limits<std::size_t>::max() - kHeader) return nullptr;
  void* base = std::malloc(bytes + kHeader);
  if (base == nullptr) return nullptr;
  void* user = static_cast<char*>(base) + kHeader;
  capacity_of(user) = bytes;
  return user;
}

}  // namespace

void* sparse_lu_malloc(std::size_t bytes) {
  if (bytes == 0) bytes = 1;
  if (bytes >= kKeptBlockMinBytes) {
    Kept& k = kept();
    const std::lock_guard<std::mutex> lock(k.mutex);
    // The smallest kept block that holds the request without wasting more than half of it.
    std::size_t best = k.blocks.size();
    for (std::size_t i = 0; i < k.blocks.size(); ++i) {
      const std::size_t cap = capacity_of(k.blocks[i]);
      if (cap >= bytes && static_cast<double>(bytes) >= kKeptBlockMinFill * static_cast<double>(cap) &&
          (best == k.blocks.size() || cap < capacity_of(k.blocks[best])))
        best = i;
    }
    if (best != k.blocks.size()) {
      void* user = k.blocks[best];
      k.blocks.erase(k.blocks.begin() + static_cast<std::ptrdiff_t>(best));
      k.bytes -= capacity_of(user);
      return user;
    }
  }
  return fresh(bytes);
}

void* sparse_lu_calloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > std::numeric_limits<std::size_t>::max() / size) return nullptr;
  void* user = sparse_lu_malloc(count * size);
  if (user != nullptr) std::memset(user, 0, count * size);
  return user;
}

void sparse_lu_free(void* user) {
  if (user == nullptr) return;
  const std::size_t cap = capacity_of(user);
  if (cap >= kKeptBlockMinBytes) {
    Kept& k = kept();
    const std::lock_guard<std::mutex> lock(k.mutex);
    if (k.bytes + cap <= kKeptBlocksMaxBytes) {
      k.blocks.push_back(user);
      k.bytes += cap;
      return;
    }
  }
  std::free(static_cast<char*>(user) - kHeader);
}

void* sparse_lu_realloc(void* user, std::size_t bytes) {
  if (user == nullptr) return sparse_lu_malloc(bytes);
  const std::size_t cap = capacity_of(user);
  if (bytes <= cap) return user;  // shrinking (UMFPACK trims its block at the end) keeps it
  void* grown = sparse_lu_malloc(bytes);
  if (grown == nullptr) return nullptr;  // the old block stays valid, as realloc's contract says
  std::memcpy(grown, user, cap);
  sparse_lu_free(user);
  return grown;
}

std::size_t sparse_lu_kept_bytes() {
  Kept& k = kept();
  const std::lock_guard<std::mutex> lock(k.mutex);
  return k.bytes;
}

void sparse_lu_release_kept() {
  Kept& k = kept();
  const std::lock_guard<std::mutex> lock(k.mutex);
  for (void* user : k.blocks) std::free(static_cast<char*>(user) - kHeader);
  k.blocks.clear();
  k.bytes = 0;
}

void use_sparse_lu_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config.malloc_func = sparse_lu_malloc;
    SuiteSparse_config.calloc_func = sparse_lu_calloc;
    SuiteSparse_config.realloc_func = sparse_lu_realloc;
    SuiteSparse_config.free_func = sparse_lu_free;
  });
}

}  // namespace telltale::structure::detail

// bifa/bifa.hpp: a thin header-only C++17 wrapper over the C API
// (bifa/bifa.h): RAII owners for each handle, errors as bifa::Error
// values. It adds no behaviour: every call is the C call, and the C header's
// contract (ownership, threads, frames) holds as written there.
//
//   bifa::Pack pack;
//   if (bifa::Error e = bifa::Pack::open("styles/yan", pack)) { std::cerr << e.message(); return 1; }
//   bifa::Character c;
//   if (bifa::Error e = pack.style(strokes, n, c)) ...
//   for (std::size_t k = 0; k < c->segment_count; ++k) std::cout << c->segments[k].style;
#ifndef BIFA_BIFA_HPP
#define BIFA_BIFA_HPP

#include "bifa/bifa.h"

#include <cstddef>
#include <utility>

namespace bifa {

// A bifa_error; true when it is an error.
class Error {
 public:
  Error() : m_error{BIFA_OK, {0}} {}
  explicit Error(const bifa_error& e) : m_error(e) {}
  explicit operator bool() const { return m_error.status != BIFA_OK; }
  int status() const { return m_error.status; }
  const char* message() const { return m_error.message; }

 private:
  bifa_error m_error;
};

// Owns one C object and frees it with Free; movable, not copyable.
template <typename T, void (*Free)(T*)>
class Owner {
 public:
  Owner() = default;
  explicit Owner(T* p) : m_p(p) {}
  ~Owner() { Free(m_p); }
  Owner(Owner&& o) noexcept : m_p(std::exchange(o.m_p, nullptr)) {}
  Owner& operator=(Owner&& o) noexcept {
    if (this != &o) {
      Free(m_p);
      m_p = std::exchange(o.m_p, nullptr);
    }
    return *this;
  }
  Owner(const Owner&) = delete;
  Owner& operator=(const Owner&) = delete;
  T* get() const { return m_p; }
  T* operator->() const { return m_p; }
  explicit operator bool() const { return m_p != nullptr; }
  // For the C calls' out-parameters: frees what is held first.
  T** out() {
    Free(m_p);
    m_p = nullptr;
    return &m_p;
  }

 private:
  T* m_p = nullptr;
};

using Character = Owner<bifa_character, bifa_character_free>;
using Rendering = Owner<bifa_rendering, bifa_rendering_free>;
using Traces = Owner<bifa_traces, bifa_traces_free>;

class Pack : public Owner<bifa_pack, bifa_close> {
 public:
  static Error open(const char* path, Pack& out) { return Error(bifa_open(path, out.out())); }
  const char* name() const { return bifa_pack_name(get()); }
  Error style(const bifa_trajectory* strokes, std::size_t count, Character& out) {
    return Error(bifa_style(get(), strokes, count, out.out()));
  }
};

inline Error render(const Character& character, int size, Rendering& out) {
  return Error(bifa_render(character.get(), size, out.out()));
}

inline Error readTraces(const char* path, Traces& out) { return Error(bifa_traces_read(path, out.out())); }

}  // namespace bifa

#endif  // BIFA_BIFA_HPP

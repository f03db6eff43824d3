// What every file of the C boundary shares: the handles' definitions, the per-thread message, the
// floating-point guard and `guarded`, which turns every C++ exception into a status code.
#ifndef SPLASH_SRC_C_API_SUPPORT_HPP
#define SPLASH_SRC_C_API_SUPPORT_HPP

#include <splash/splash.h>

#include <splash/errors.hpp>
#include <splash/means_table.hpp>
#include <splash/model.hpp>
#include <splash/sampling.hpp>

#include <cfenv>
#include <exception>
#include <new>
#include <string>

struct splash_model {
  splash::Model model;
};

struct splash_bed {
  splash::Bed bed;
};

struct splash_generator {
  splash::Generator generator;
};

struct splash_means_table {
  splash::MeansTable table;
};

namespace splash::c_api {

/// This thread's last error message (c_api.cpp).
extern thread_local std::string last_error;

/// Masks FP traps for the duration of a call, then restores the caller's environment (flags raised
/// inside the library are discarded with it).
class FloatingPointGuard {
 public:
  FloatingPointGuard() { std::feholdexcept(&saved_); }
  ~FloatingPointGuard() { std::fesetenv(&saved_); }
  FloatingPointGuard(const FloatingPointGuard&) = delete;
  FloatingPointGuard& operator=(const FloatingPointGuard&) = delete;

 private:
  std::fenv_t saved_{};
};

struct NullArgument {
  const char* name;
};

/// A caller's array was too small; the message is already in last_error.
struct BufferTooSmall {};

template <typename T>
inline T& require(T* pointer, const char* name) {
  if (!pointer) throw NullArgument{name};
  return *pointer;
}

inline void require_count(int64_t n) {
  if (n < 0) throw splash::Error("n = " + std::to_string(n) + " is invalid: an array length must be >= 0");
}

/// Runs `body`, translating its outcome into a status.
template <typename Body>
inline int32_t guarded(Body&& body) {
  FloatingPointGuard guard;
  last_error.clear();
  try {
    body();
    return SPLASH_OK;
  } catch (const BufferTooSmall&) {
    return SPLASH_ERROR_BUFFER_TOO_SMALL;
  } catch (const NullArgument& e) {
    last_error = std::string(e.name) + " is a null pointer";
    return SPLASH_ERROR_INVALID_ARGUMENT;
  } catch (const splash::ModelFileError& e) {
    last_error = e.what();
    return SPLASH_ERROR_MODEL_FILE;
  } catch (const splash::OutOfRangeError& e) {
    last_error = e.what();
    return SPLASH_ERROR_OUT_OF_RANGE;
  } catch (const splash::UnknownModelError& e) {
    last_error = e.what();
    return SPLASH_ERROR_UNKNOWN_MODEL;
  } catch (const splash::Error& e) {
    last_error = e.what();
    return SPLASH_ERROR_INVALID_ARGUMENT;
  } catch (const std::bad_alloc&) {
    last_error = "out of memory";
    return SPLASH_ERROR_INTERNAL;
  } catch (const std::exception& e) {
    last_error = std::string("internal error: ") + e.what();
    return SPLASH_ERROR_INTERNAL;
  } catch (...) {
    last_error = "internal error: unknown exception";
    return SPLASH_ERROR_INTERNAL;
  }
}

}  // namespace splash::c_api

#endif

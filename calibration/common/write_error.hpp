// A file the calibration writes (results, run.toml, packings) could not be written: a full disk, a
// file size limit, a read-only folder. What was written before is intact; splash-calibrate reports it
// with its own exit status (74, EX_IOERR), so that a script tells it from bad input and from Ctrl-C.
#ifndef COMMON_WRITE_ERROR_HPP
#define COMMON_WRITE_ERROR_HPP

#include <stdexcept>

namespace common {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace common

#endif

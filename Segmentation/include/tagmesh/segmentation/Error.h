#pragma once
// The one error type of TagMesh for bad input: the message names the file, field or
// parameter and what was expected. The CLI prints it on one line and exits 2.
#include <stdexcept>
#include <string>

namespace tagmesh {

class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace tagmesh

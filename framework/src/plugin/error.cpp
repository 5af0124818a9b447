// error.cpp — the key functions of the exception classes of rotorlab/error.hpp.
//
// Defined here, in the kernel library, so that their vtables, typeinfo and destructors exist only
// in the kernel: an exception thrown by a plugin and destroyed after its handler never runs code
// of the plugin library (which may be unloaded by then).
#include <rotorlab/error.hpp>

namespace rotorlab {

ConfigError::~ConfigError() = default;
Error::~Error() = default;

}  // namespace rotorlab

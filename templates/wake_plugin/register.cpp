// Registration of the constant-inflow wake (the only file that knows the plugin system).
#include <rotorlab/plugin.hpp>

#include "constant_inflow.hpp"

ROTORLAB_PLUGIN("wake_constant", "1.0.0", registrar) {
  registrar.add<rotorlab::WakeModel, ConstantInflow>("constant_inflow");
}

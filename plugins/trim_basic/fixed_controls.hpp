// fixed_controls.hpp — the "wind tunnel" trim law: controls are held at their initial values.
#pragma once
#include <rotorlab/params.hpp>
#include <rotorlab/services.hpp>
#include <rotorlab/trim_law.hpp>

class FixedControls final : public rotorlab::TrimLaw {
 public:
  static rotorlab::ParamSchema schema() {
    return rotorlab::ParamSchema("Wind-tunnel trim: controls held at their initial values.");
  }
  FixedControls(const rotorlab::Params&, const rotorlab::Services&) {}
  void update(const rotorlab::Step&, const rotorlab::Scene&, rotorlab::ControlSet&) override {}
  void save_state(rotorlab::StateWriter&) const override {}  // stateless
  void load_state(rotorlab::StateReader&) override {}
  rotorlab::TrimStatus status() const override {
    rotorlab::TrimStatus s;
    s.converged = true;  // nothing to converge
    return s;
  }
};

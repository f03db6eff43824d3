// Where a drawn splash event goes: a SplashEvent (the scalar Bed::sample) or one row of an EventBatch
// (the batched one). The event samplers (event.cpp, comsalt_draws.hpp) are templates on the sink, so
// both calls take the same draws.
#ifndef SPLASH_SRC_EVENT_SINKS_HPP
#define SPLASH_SRC_EVENT_SINKS_HPP

#include <splash/event.hpp>

#include <cstddef>

namespace splash::detail {

struct EventSink {
  SplashEvent& event;
  void rebound(double e, double vx, double vz) {
    event.rebound = true;
    event.e = e;
    event.rebound_velocity = {vx, vz};
  }
  void ejectum(double vx, double vz) { event.ejecta.push_back({vx, vz}); }
  void energy_limited() { event.energy_limited = true; }
};

struct BatchSink {
  EventBatch& batch;
  std::size_t i;
  void rebound(double, double vx, double vz) {
    batch.rebound[i] = 1;
    batch.rebound_vx[i] = vx;
    batch.rebound_vz[i] = vz;
  }
  void ejectum(double vx, double vz) {
    batch.ejecta_vx.push_back(vx);
    batch.ejecta_vz.push_back(vz);
  }
  void energy_limited() { batch.energy_limited[i] = 1; }
};

}  // namespace splash::detail

#endif

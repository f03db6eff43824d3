// A model of schema splash-model/2 with every law term of that schema (the smooth onset, the
// threshold on the energy the bed takes, the smooth cohesion form), for the runtime's tests.
#ifndef TESTS_RUNTIME_SCHEMA_TWO_MODEL_HPP
#define TESTS_RUNTIME_SCHEMA_TWO_MODEL_HPP

#include <string>

/// Its text, with `appended` (e.g. an [uncertainty.band] table) at the end.
inline std::string schema_two_model(const std::string& appended = "") {
  return R"(schema = "splash-model/2"
name = "smooth"

[source]
kind = "calibration"
citation = "unit test"

[rebound]
A = 0.72
B = 0.41
A_z = 0.37
B_z = 0.22

[ejecta]
Fr_c0 = 16.0
alpha = 0.7
onset_width = 0.58
threshold_angle_exponent = 1.0

[cohesion]
form = "smooth_power_laws"
Co_c0 = 800.0
Co_c0_N0 = 17.0
Omega0 = 0.01
beta_Frc = 0.13
beta_N0 = 0.95
delta_Frc = 0.02
delta_N0 = 0.35

[range]
Fr = [10.0, 120.0]
theta_deg = [10.0, 60.0]
Co = [0.0, 1000.0]
Omega = [0.0, 0.1]
)" + appended;
}

#endif

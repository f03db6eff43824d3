// Umbrella header of the splash runtime library (C++17 and later).
#ifndef SPLASH_SPLASH_HPP
#define SPLASH_SPLASH_HPP

#include <splash/distributions.hpp>
#include <splash/errors.hpp>
#include <splash/laws.hpp>
#include <splash/means_table.hpp>
#include <splash/model.hpp>
#include <splash/sampling.hpp>
#include <splash/units.hpp>
#include <splash/version.hpp>

#endif

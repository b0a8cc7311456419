#pragma once
// A grain that passed through a defect (into the pipe, or across an orifice plane).
#include <cstddef>

#include "particles.hpp"

namespace sinkhole::dem {

template <int Dim>
struct ErosionEvent {
  double time = 0.0;          // s
  std::size_t step = 0;
  GrainId id = 0;
  GrainTag tag = GrainTag::original;
  double radius = 0.0;        // m
  double volume = 0.0;        // solid volume (m^3; a 2D disk stands for its sphere)
  double mass = 0.0;          // kg
  Vec<Dim> position = Vec<Dim>::Zero();
  Vec<Dim> velocity = Vec<Dim>::Zero();
  std::size_t wall = 0;       // index of the wall whose defect it passed
};

/// What an erosion handler did with the grain: let the system remove it, or keep it (the
/// handler moved it elsewhere, e.g. back on top of the bed as a supplied grain).
enum class ErosionAction { remove, keep };

}  // namespace sinkhole::dem

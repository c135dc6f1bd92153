#pragma once
// The simulation cell: periodic in x with length L, bounded in y by particle walls.

namespace orowan::kernel {

struct Box {
  double length = 0.0;  // L [m], period in x
  double height = 0.0;  // H [m], y of the top wall row's centres (bottom row at y = 0)
  double depth = 0.0;   // d [m], the thickness of the 2D layer; volume V = L H d
  double volume() const { return length * height * depth; }
};

}  // namespace orowan::kernel

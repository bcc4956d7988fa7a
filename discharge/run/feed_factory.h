// The feed of a discharge run, made the way an EDEM particle factory makes it: every block and
// every loose granule of the fill exists from the start as dormant spheres (inactive, out of the
// simulation) and is created, when it is due, at a random free place in a box-shaped region above
// the fertilizer box, moving down at the feed speed (paper 2.4.2: blocks generated at t = 0.12 s,
// falling at 0.6 m/s). An item is created only where none of its spheres overlaps a sphere in
// play; one that finds no free place waits for the next try, as a factory does when its region
// is full, and so do the items due after it: items are created in order of due time, so blocks
// due in the middle of a fill lie among its granules, not on top of them.
//
// Deterministic for any thread count and across checkpoint/resume: the tries happen at fixed step
// counts, the places tried are a hash of (seed, item, try, attempt) rather than a random stream
// with state, and what has been created is read off the spheres' state, so nothing of the
// factory needs saving.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bond_model/step/simulation.h"
#include "util/vec.h"

namespace bpm {

struct FeedOptions {
  double fill_mass = 0.0;        // kg of loose granules (the block's mean granule size); 0: none
  double fill_time = 0.24;       // s, the fill is due evenly over [0, fill_time]: twice the
                                 // block time, so the blocks fall in the middle of it
  double block_time = 0.12;      // s, the blocks are due (paper Fig. 9a: generated at 0.12 s)
  bool blocks_at_start = false;  // blocks laid in the hopper at t = 0 instead (a lattice)
  double region_gap = 0.005;     // m, the factory region's floor above the box's rim
  double region_height = 0.030;  // m, its height (it spans the rim's opening in x and y)
  double check_interval = 1e-3;  // s, how often the factory tries to create what is due
  int attempts = 30;             // places tried per item per try

  bool IsValid(std::string* error) const;
};

// The region where items are created (axis-aligned box, m).
struct FeedRegion {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

// Sphere states of a discharge run (DischargeLoopState::state).
enum FeedSphereState : std::uint8_t { kInPlay = 0, kLanded = 1, kRemoved = 2, kWaiting = 3 };

class FeedGrid;  // feed_factory.cc: the spheres near the region, hashed into cells

class FeedFactory {
 public:
  FeedFactory() = default;
  FeedFactory(const FeedRegion& region, double speed, int check_steps, int attempts,
              std::uint64_t seed);

  // One item: spheres [first, first + offsets.size()) of the simulation, dormant, created at
  // centre + offsets[k] once t >= due. Items must be added in order of due time.
  void Add(double due, int first, std::vector<Vec3> offsets, const std::vector<double>& radii);

  // After a step: on every check_steps-th step, creates every due item that fits (state
  // kWaiting -> kInPlay). Returns the number of items created.
  int Create(Simulation& sim, std::vector<std::uint8_t>* state);

  int items() const { return static_cast<int>(items_.size()); }
  int waiting(const std::vector<std::uint8_t>& state) const;  // items not yet created

 private:
  struct Item {
    double due;
    int first, count;
    double reach;  // m, the item's bounding radius about its centre
    int offset0;   // index of its first offset in offsets_
  };
  // No sphere of `item` placed at `centre` overlaps a sphere of `grid` (radii up to r_play).
  bool Fits(const Simulation& sim, const Item& item, const Vec3& centre, const FeedGrid& grid,
            double r_play) const;

  FeedRegion region_;
  double speed_ = 0.0;
  int check_steps_ = 1;
  int attempts_ = 1;
  std::uint64_t seed_ = 0;
  std::vector<Item> items_;
  std::vector<Vec3> offsets_;
  double max_radius_ = 0.0;  // m, the largest sphere of any item
};

// Three uniforms in [0, 1) from a hash of four integers (SplitMix64 finaliser, Steele et al.
// 2014); the factory's stateless source of places.
void HashUniforms(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c,
                  double u[3]);

}  // namespace bpm

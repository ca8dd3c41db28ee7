// The generic model: labelled rectangles in the r-z half plane (`model: regions`), the
// contract every other model (a gear, a user's actuator) is expanded into. SI inside; the
// file is in mm, A/mm^2 and degrees.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "solver/bh_curve.hpp"

namespace YAML {
class Node;
}

namespace zg::model {

struct Material {
  enum class Type { Magnet, Linear, BHTable };
  std::string name;
  Type type = Type::Linear;
  double Br = 0;         // T (magnets)
  double mu_rec = 1;     // recoil permeability (magnets)
  double mu_r = 1;       // linear
  std::shared_ptr<const solver::BHCurve> curve;  // B-H table
  double density = 0;    // kg/m^3 (0 if not given)
  double Hcj = 0;        // A/m, intrinsic coercivity (magnets; 0 if not given)
  // The knee of the intrinsic curve, where irreversible loss starts, as a fraction of Hcj
  // (the loop's squareness Hk/Hcj). Grade charts rarely give it; sintered NdFeB reaches
  // 0.9 or better, so 0.9 is the stated default.
  static constexpr double kDefaultKneeFraction = 0.9;
  double knee_fraction = kDefaultKneeFraction;
  double knee() const { return knee_fraction * Hcj; }  // A/m; the magnet is lost where H.M_hat < -knee()
  // A magnet's working point is H . M_hat where all but this share of its volume stays above
  // (solver::magnet_working_points: a corner singularity alone does not count as a lost magnet).
  static constexpr double kDemagVolumeFraction = 0.005;
  double conductivity = 0;  // S/m (0: an insulator, or not given); eddy damping only
  bool laminated = false;   // carries no azimuthal current (laminations, bonded powder)
  bool is_vacuum() const { return type == Type::Linear && mu_r == 1.0; }
};

struct Region {
  std::string name, body, material;
  double r0 = 0, r1 = 0, z0 = 0, z1 = 0;  // m
  double magnetization_angle = 0;         // rad from +r towards +z (+z = pi/2)
  bool has_magnetization = false;
  double current_density = 0;             // A/m^2, azimuthal
  double mesh_size = 0;                   // m, 0 = global
  double corner_size = 0;                 // m, at its corners; 0: the mesh's corner_factor x its size
};

struct Boundary {
  enum class Type { Open, Dirichlet, Periodic, AntiPeriodic };
  Type type = Type::Open;
  double radius = 0;          // open / dirichlet: half-disk radius (m)
  double z_centre = 0;        // open / dirichlet: centre on the axis (m)
  double z0 = 0, z1 = 0;      // periodic: the period
  double r_max = 0;           // periodic: A = 0 at r = r_max
};

struct MeshSettings {
  double size = 2e-3, min_size = 2e-4;  // m
  int order = 2;
  double min_angle_deg = 25;
  double grading = 0;  // growth of the size with distance; 0: 0.3 for order 2, 0.1 for order 1
  double corner_factor = 0.25;  // size at material corners, relative to the region's
  double gap_layers = 3.5;      // element layers across a thin gap between regions
};

struct RegionsModel {
  std::string file;
  std::vector<Material> materials;
  std::vector<Region> regions;
  Boundary boundary;
  MeshSettings mesh;
  std::vector<std::string> bodies;  // in order of first appearance

  const Material& material_of(const Region& r) const;
  int body_index(const std::string& name) const;  // -1 if none
};

// Reads and validates a regions model; every problem is an InputError naming file and key.
RegionsModel load_regions_model(const std::string& path);

// A magnet's `knee_fraction_of_Hcj` (regions models and gear designs alike), 0.5 .. 1.
class YamlAccess;
double parse_knee_fraction(const YamlAccess& y, const YAML::Node& n, const std::string& key);

}  // namespace zg::model

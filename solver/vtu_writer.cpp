#include "solver/vtu_writer.hpp"

#include <cctype>
#include <cmath>
#include <iomanip>

namespace zg::solver {
namespace {
constexpr double kMm = 1e3;  // coordinates are written in mm
constexpr int kEdgeEnds[3][2] = {{0, 1}, {1, 2}, {2, 0}};

// Where element e integrates local node i.
mesh::Point local_point(const FeSpace& s, size_t e, int i) {
  if (i < 3) return s.corners[e][i];
  const auto& a = s.corners[e][kEdgeEnds[i - 3][0]];
  const auto& b = s.corners[e][kEdgeEnds[i - 3][1]];
  return {0.5 * (a.r + b.r), 0.5 * (a.z + b.z)};
}

// Array names in XML: letters, digits and '_' (anything else becomes '_').
std::string name_safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return s;
}

void int_array(std::ostream& out, const std::string& name, const std::vector<int>& v) {
  out << "<DataArray type=\"Int32\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (int x : v) out << x << '\n';
  out << "</DataArray>\n";
}
}  // namespace

void centroid_flux_density(const MagnetostaticSystem& sys, const std::vector<double>& A, int e,
                           double& Br, double& Bz) {
  double r, z;
  sys.flux_density(e, A, 1.0 / 3, 1.0 / 3, Br, Bz, r, z);
}

size_t write_vtu(std::ostream& out, const MagnetostaticSystem& sys, const Eigen::VectorXd& x,
                 const std::vector<CellTag>& tags, const std::vector<CellField>& fields) {
  const FeSpace& s = sys.space();
  const std::vector<double> Af = sys.field_values(x), An = sys.node_values(x);
  const int npe = s.order == 1 ? 3 : 6;
  const size_t ne = s.elements.size();
  // Shared points: the nodes at their own positions. An element whose local node sits
  // elsewhere (a period away) gets a point of its own there, with the value it sees.
  std::vector<mesh::Point> pts(s.nodes.begin(), s.nodes.end());
  std::vector<double> av(An.begin(), An.end());
  std::vector<size_t> conn(ne * npe);
  const double tol = 1e-9 * std::max(1.0, [&] {
    double m = 0;
    for (const auto& p : s.nodes) m = std::max({m, std::abs(p.r), std::abs(p.z)});
    return m;
  }());
  for (size_t e = 0; e < ne; ++e)
    for (int i = 0; i < npe; ++i) {
      const int node = s.elements[e][i];
      const mesh::Point p = local_point(s, e, i);
      const double a = s.local_sign[e][i] * Af[node];
      if (std::abs(p.r - s.nodes[node].r) <= tol && std::abs(p.z - s.nodes[node].z) <= tol) {
        conn[e * npe + i] = node;
      } else {
        conn[e * npe + i] = pts.size();
        pts.push_back(p);
        av.push_back(a);
      }
    }
  out << std::setprecision(10);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<FieldData>\n";
  // Coordinates: x = r, y = z, in mm (the report's unit); the arrays carry theirs.
  int_array(out, "coordinates_mm_x_r_y_z", {1});
  for (const auto& t : tags)
    for (const auto& [v, label] : t.legend) int_array(out, t.name + "_" + std::to_string(v) + "_" + name_safe(label), {v});
  out << "</FieldData>\n<Piece NumberOfPoints=\"" << pts.size() << "\" NumberOfCells=\"" << ne << "\">\n";
  out << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : pts) out << p.r * kMm << ' ' << p.z * kMm << " 0\n";
  out << "</DataArray></Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (size_t k = 0; k < conn.size(); ++k) out << conn[k] << ((k + 1) % npe ? ' ' : '\n');
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << (e + 1) * npe << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << (npe == 3 ? 5 : 22) << '\n';
  out << "</DataArray>\n</Cells>\n";
  out << "<PointData Scalars=\"A_Wb_per_m\">\n<DataArray type=\"Float64\" Name=\"A_Wb_per_m\" format=\"ascii\">\n";
  for (double a : av) out << a << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"flux_2pi_rA_Wb\" format=\"ascii\">\n";
  for (size_t k = 0; k < av.size(); ++k) out << 2 * M_PI * pts[k].r * av[k] << '\n';
  out << "</DataArray>\n</PointData>\n<CellData Vectors=\"B_T\">\n";
  std::vector<double> br(ne), bz(ne), hr(ne), hz(ne);
  for (size_t e = 0; e < ne; ++e) {
    centroid_flux_density(sys, Af, static_cast<int>(e), br[e], bz[e]);
    const auto mp = evaluate(sys.physics_of_element(static_cast<int>(e)).law, br[e], bz[e]);
    hr[e] = mp.Hr, hz[e] = mp.Hz;
  }
  out << "<DataArray type=\"Float64\" Name=\"B_T\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << br[e] << ' ' << bz[e] << " 0\n";
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"Bmag_T\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << std::hypot(br[e], bz[e]) << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"H_A_per_m\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << hr[e] << ' ' << hz[e] << " 0\n";
  out << "</DataArray>\n";
  for (const auto& t : tags) int_array(out, t.name, t.values);
  for (const auto& f : fields) {
    out << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" format=\"ascii\">\n";
    for (double v : f.values) out << v << '\n';
    out << "</DataArray>\n";
  }
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return pts.size();
}

}  // namespace zg::solver

#include "impact/dem/neighbor_list.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>

#include "impact/support/error.hpp"

namespace impact::dem {

void PairArrays::resize(std::size_t n) {
  i.resize(n);
  j.resize(n);
  shift_x.resize(n);
  shift_z.resize(n);
  kn.resize(n);
  damping_base.resize(n);
  spring.resize(3 * n);
  spring_next.resize(3 * n);
  result.resize(n);
  touching.resize(n);
}

void NeighborList::clear() {
  pairs_.resize(0);
  previous_.resize(0);
  near_.clear();
}

void NeighborList::update_near(const std::vector<Vec3>& position, const std::vector<double>& radius,
                               double gap) {
  near_.clear();
  near_reference_ = position;
  near_gap_ = gap;
  const PairArrays& pairs = pairs_;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const double cut = radius[pairs.i[p]] + radius[pairs.j[p]] + gap;
    if (pairs.touching[p] || pairs.separation(p, position).squaredNorm() < cut * cut) {
      near_.push_back(static_cast<std::int32_t>(p));
    }
  }
}

namespace {

// Cells per periodic direction: at least 3 so that the 3 neighbour cells are
// distinct, otherwise a single cell (every sphere is a candidate).
int periodic_cells(double length, double cell) {
  const int n = static_cast<int>(std::floor(length / cell));
  return n >= 3 ? n : 1;
}

}  // namespace

void NeighborList::build(const std::vector<Vec3>& reference, const std::vector<double>& radius,
                         const std::vector<double>& mass, const Box& box, double skin,
                         const ContactModel& model) {
  ++builds_;
  const auto n = static_cast<std::int32_t>(reference.size());
  std::swap(pairs_, previous_);
  pairs_.resize(0);
  if (n == 0) return;

  const double r_max = *std::max_element(radius.begin(), radius.end());
  const double cell = 2.0 * r_max + skin;
  const int nx = periodic_cells(box.lx, cell);
  const int nz = periodic_cells(box.lz, cell);
  double y_min = reference[0].y(), y_max = y_min;
  for (const Vec3& x : reference) {
    y_min = std::min(y_min, x.y());
    y_max = std::max(y_max, x.y());
  }
  const int ny = static_cast<int>(std::floor((y_max - y_min) / cell)) + 1;
  const auto n_cells = static_cast<std::size_t>(nx) * ny * nz;

  // Counting sort of the spheres into cells.
  sphere_cell_.resize(n);
  cell_start_.assign(n_cells + 1, 0);
  for (std::int32_t s = 0; s < n; ++s) {
    const Vec3& x = reference[s];
    const int ix = std::clamp(static_cast<int>(x.x() / box.lx * nx), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>((x.y() - y_min) / cell), 0, ny - 1);
    const int iz = std::clamp(static_cast<int>(x.z() / box.lz * nz), 0, nz - 1);
    sphere_cell_[s] = (iy * nz + iz) * nx + ix;
    ++cell_start_[sphere_cell_[s] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::int32_t>& fill = scratch_;
    fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::int32_t s = 0; s < n; ++s) cell_items_[fill[sphere_cell_[s]]++] = s;
  }

  const int dx_lo = nx >= 3 ? -1 : 0, dx_hi = nx >= 3 ? 1 : 0;
  const int dz_lo = nz >= 3 ? -1 : 0, dz_hi = nz >= 3 ? 1 : 0;
  std::vector<std::int32_t>& found = scratch_;
  for (std::int32_t a = 0; a < n; ++a) {
    found.clear();
    const int c = sphere_cell_[a];
    const int ix = c % nx, iz = (c / nx) % nz, iy = c / (nx * nz);
    const Vec3& xa = reference[a];
    for (int oy = -1; oy <= 1; ++oy) {
      const int cy = iy + oy;
      if (cy < 0 || cy >= ny) continue;
      for (int oz = dz_lo; oz <= dz_hi; ++oz) {
        const int cz = (iz + oz + nz) % nz;
        for (int ox = dx_lo; ox <= dx_hi; ++ox) {
          const int cx = (ix + ox + nx) % nx;
          const int cc = (cy * nz + cz) * nx + cx;
          for (std::int32_t k = cell_start_[cc]; k < cell_start_[cc + 1]; ++k) {
            const std::int32_t b = cell_items_[k];
            if (b <= a) continue;
            const Vec3& xb = reference[b];
            double dx = xa.x() - xb.x();
            double dz = xa.z() - xb.z();
            dx += minimum_image_shift(dx, box.lx);
            dz += minimum_image_shift(dz, box.lz);
            const double dy = xa.y() - xb.y();
            const double cut = radius[a] + radius[b] + skin;
            if (dx * dx + dy * dy + dz * dz < cut * cut) found.push_back(b);
          }
        }
      }
    }
    std::sort(found.begin(), found.end());
    for (const std::int32_t b : found) {
      const Vec3& xb = reference[b];
      const double raw_x = xa.x() - xb.x(), raw_z = xa.z() - xb.z();
      const double kn = model.normal_stiffness(effective_radius(radius[a], radius[b]));
      pairs_.i.push_back(a);
      pairs_.j.push_back(b);
      pairs_.shift_x.push_back(minimum_image_shift(raw_x, box.lx));
      pairs_.shift_z.push_back(minimum_image_shift(raw_z, box.lz));
      pairs_.kn.push_back(kn);
      pairs_.damping_base.push_back(model.damping_base(effective_mass(mass[a], mass[b]), kn));
    }
  }

  // Carry contact histories over by (i, j); both lists are sorted by key.
  const std::size_t m = pairs_.i.size();
  if (m > static_cast<std::size_t>(INT32_MAX)) {
    throw InputError("too many neighbour pairs (" + std::to_string(m) +
                     "): pair indices are 32-bit");
  }
  pairs_.spring.assign(3 * m, 0.0);
  pairs_.spring_next.assign(3 * m, 0.0);
  pairs_.result.assign(m, PairResult{});
  pairs_.touching.assign(m, 0);
  std::size_t q = 0;
  const std::size_t m_old = previous_.i.size();
  for (std::size_t p = 0; p < m && q < m_old; ++p) {
    const std::uint64_t k = PairArrays::key(pairs_.i[p], pairs_.j[p]);
    while (q < m_old && PairArrays::key(previous_.i[q], previous_.j[q]) < k) ++q;
    if (q < m_old && PairArrays::key(previous_.i[q], previous_.j[q]) == k) {
      for (int d = 0; d < 3; ++d) pairs_.spring[3 * p + d] = previous_.spring[3 * q + d];
      pairs_.result[p] = previous_.result[q];
      pairs_.touching[p] = previous_.touching[q];
    }
  }
}

}  // namespace impact::dem

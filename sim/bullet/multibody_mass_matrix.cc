#include "sim/bullet/multibody_mass_matrix.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <cmath>

namespace wmr {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// The base's block of L and of W = L^-1 (6 x 6, lower), in fixed arrays so that their
// loops unroll with constant offsets.
using Block = double[6][6];

// block(i, c) -= x_i x_c for c <= i < 6.
void subtract_outer_product(const double* __restrict x, Block& __restrict block) {
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
#pragma GCC unroll 6
    for (int c = 0; c <= i; ++c) block[i][c] -= x[i] * x[c];
  }
}

// row_c -= sum_{c <= j < 6} lower_j W(j, c) for c < 6.
void subtract_product(const double* __restrict lower, const Block& __restrict w,
                      double* __restrict row) {
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
    for (int c = 0; c <= j; ++c) row[c] -= lower[j] * w[j][c];
  }
}

// L^T L of the block, in place, its last column first; false unless positive definite.
bool factor(Block& f) {
#pragma GCC unroll 6
  for (int k = 5; k >= 0; --k) {
    if (!(f[k][k] > 0.0)) return false;
    f[k][k] = std::sqrt(f[k][k]);
    const double reciprocal = 1.0 / f[k][k];
#pragma GCC unroll 6
    for (int c = 0; c < k; ++c) f[k][c] *= reciprocal;
#pragma GCC unroll 6
    for (int i = 0; i < k; ++i) {
#pragma GCC unroll 6
      for (int c = 0; c <= i; ++c) f[i][c] -= f[k][i] * f[k][c];
    }
  }
  return true;
}

// W = L^-1 of the block (L W = I, row by row).
void invert(const Block& __restrict f, Block& __restrict w) {
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) w[i][c] = 0.0;
#pragma GCC unroll 6
    for (int j = 0; j < i; ++j) {
#pragma GCC unroll 6
      for (int c = 0; c <= j; ++c) w[i][c] -= f[i][j] * w[j][c];
    }
    const double reciprocal = 1.0 / f[i][i];
#pragma GCC unroll 6
    for (int c = 0; c < i; ++c) w[i][c] *= reciprocal;
    w[i][i] = reciprocal;
  }
}

}  // namespace

void MultibodyMassMatrix::Inertia::add(const Inertia& other) {
  mass += other.mass;
  moment += other.moment;
  xx += other.xx;
  yy += other.yy;
  zz += other.zz;
  xy += other.xy;
  xz += other.xz;
  yz += other.yz;
}

bool MultibodyMassMatrix::covers(const btMultiBody& body) {
  if (body.isBaseStaticOrKinematic()) return false;
  for (int i = 0; i < body.getNumLinks(); ++i) {
    if (body.isLinkAndAllAncestorsKinematic(i)) return false;
  }
  return true;
}

bool MultibodyMassMatrix::update(const btMultiBody& body) {
  const int links = body.getNumLinks();
  const int n = body.getNumDofs() + 6;
  size_ = n;
  const auto entries = at(n * n);
  mass_.resize(entries);
  factor_.resize(entries);
  inverse_lower_.resize(entries);
  parent_.resize(at(n));
  angular_.resize(at(n));
  linear_.resize(at(n));
  last_column_.resize(at(links + 1));
  rotation_.resize(at(links + 1));
  centre_.resize(at(links + 1));
  subtree_.resize(at(links + 1));

  // The tree of columns: the base's six in a chain, then each link's below the last
  // column of its parent.
  for (int k = 0; k < 6; ++k) parent_[at(k)] = k - 1;
  last_column_[0] = 5;
  // Bullet keeps the base's world-to-base rotation and each link's parent-to-link one;
  // a link's parent comes before it.
  rotation_[0] = btMatrix3x3(body.getWorldToBaseRot()).transpose();
  base_centre_ = body.getBasePos();
  centre_[0] = base_centre_;
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const auto self = at(i + 1);
    const auto parent = at(link.m_parent + 1);
    rotation_[self] = rotation_[parent].timesTranspose(btMatrix3x3(link.m_cachedRotParentToThis));
    centre_[self] = centre_[parent] + rotation_[self] * link.m_cachedRVector;
    int above = last_column_[parent];
    for (int dof = 0; dof < link.m_dofCount; ++dof) {
      const int column = 6 + link.m_dofOffset + dof;
      parent_[at(column)] = above;
      above = column;
    }
    last_column_[self] = above;
  }

  // Each body's spatial inertia at c_0, then the subtrees', leaves first.
  for (int b = 0; b <= links; ++b) {
    const auto self = at(b);
    const double m = b == 0 ? body.getBaseMass() : body.getLink(b - 1).m_mass;
    const btVector3& principal =
        b == 0 ? body.getBaseInertia() : body.getLink(b - 1).m_inertiaLocal;
    const btMatrix3x3& r = rotation_[self];
    const btVector3 x = r[0] * principal, y = r[1] * principal, z = r[2] * principal;
    const btVector3 offset = centre_[self] - base_centre_;
    const btVector3 moment = m * offset;
    Inertia& inertia = subtree_[self];
    inertia.mass = m;
    inertia.moment = moment;
    inertia.xx = x.dot(r[0]) + moment.y() * offset.y() + moment.z() * offset.z();
    inertia.yy = y.dot(r[1]) + moment.x() * offset.x() + moment.z() * offset.z();
    inertia.zz = z.dot(r[2]) + moment.x() * offset.x() + moment.y() * offset.y();
    inertia.xy = x.dot(r[1]) - moment.x() * offset.y();
    inertia.xz = x.dot(r[2]) - moment.x() * offset.z();
    inertia.yz = y.dot(r[2]) - moment.y() * offset.z();
  }
  for (int i = links - 1; i >= 0; --i) {
    subtree_[at(body.getLink(i).m_parent + 1)].add(subtree_[at(i + 1)]);
  }

  std::fill(mass_.begin(), mass_.end(), 0.0);
  double* m = mass_.data();
  {
    // The base's columns: [J, [h]x; [h]x^T, m 1].
    const Inertia& all = subtree_[0];
    const btVector3& h = all.moment;
    const double block[6][6] = {
        {all.xx, all.xy, all.xz, 0, -h.z(), h.y()}, {all.xy, all.yy, all.yz, h.z(), 0, -h.x()},
        {all.xz, all.yz, all.zz, -h.y(), h.x(), 0}, {0, h.z(), -h.y(), all.mass, 0, 0},
        {-h.z(), 0, h.x(), 0, all.mass, 0},         {h.y(), -h.x(), 0, 0, 0, all.mass}};
    for (int r = 0; r < 6; ++r) std::copy(block[r], block[r] + 6, m + index(r, 0));
  }
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const auto self = at(i + 1);
    const Inertia& inertia = subtree_[self];
    const btVector3& h = inertia.moment;
    const btVector3 to_base = base_centre_ - centre_[self];
    for (int dof = 0; dof < link.m_dofCount; ++dof) {
      const int k = 6 + link.m_dofOffset + dof;
      const btVector3 a = rotation_[self] * link.getAxisTop(dof);
      const btVector3 l = rotation_[self] * link.getAxisBottom(dof) + a.cross(to_base);
      angular_[at(k)] = a;
      linear_[at(k)] = l;
      // The subtree's momentum when this column moves it: (J a + h x l, m l + a x h).
      const btVector3 angular(inertia.xx * a.x() + inertia.xy * a.y() + inertia.xz * a.z(),
                              inertia.xy * a.x() + inertia.yy * a.y() + inertia.yz * a.z(),
                              inertia.xz * a.x() + inertia.yz * a.y() + inertia.zz * a.z());
      const btVector3 momentum_angular = angular + h.cross(l);
      const btVector3 momentum_linear = inertia.mass * l + a.cross(h);
      m[index(k, k)] = a.dot(momentum_angular) + l.dot(momentum_linear);
      for (int c = parent_[at(k)]; c >= 6; c = parent_[at(c)]) {
        const double value =
            angular_[at(c)].dot(momentum_angular) + linear_[at(c)].dot(momentum_linear);
        m[index(k, c)] = value;
        m[index(c, k)] = value;
      }
      for (int c = 0; c < 3; ++c) {
        m[index(k, c)] = m[index(c, k)] = momentum_angular[c];
        m[index(k, 3 + c)] = m[index(3 + c, k)] = momentum_linear[c];
      }
    }
  }

  // M = L^T L from the last column to the first (RBDA, Table 6.3): column k's updates
  // reach only the columns above it, in rows that are zero elsewhere. The base's six
  // columns are above every joint's: they are one dense block, kept apart; the joints'
  // columns follow the tree.
  std::copy(mass_.begin(), mass_.end(), factor_.begin());
  double* f = factor_.data();
  for (int r = 0; r < 6; ++r) std::copy(f + index(r, 0), f + index(r, 6), base_factor_[r]);
  for (int k = n - 1; k >= 6; --k) {
    double* __restrict row = f + index(k, 0);
    if (!(row[k] > 0.0)) return false;
    row[k] = std::sqrt(row[k]);
    const double reciprocal = 1.0 / row[k];
    for (int i = parent_[at(k)]; i >= 6; i = parent_[at(i)]) row[i] *= reciprocal;
    for (int c = 0; c < 6; ++c) row[c] *= reciprocal;
    for (int i = parent_[at(k)]; i >= 6; i = parent_[at(i)]) {
      double* __restrict above = f + index(i, 0);
      const double lki = row[i];
      for (int j = i; j >= 6; j = parent_[at(j)]) above[j] -= lki * row[j];
      for (int c = 0; c < 6; ++c) above[c] -= lki * row[c];
    }
    subtract_outer_product(row, base_factor_);
  }
  if (!factor(base_factor_)) return false;
  // W = L^-1 row by row (L W = I): W has L's pattern.
  invert(base_factor_, base_inverse_);
  std::fill(inverse_lower_.begin(), inverse_lower_.end(), 0.0);
  double* w = inverse_lower_.data();
  for (int r = 0; r < 6; ++r) std::copy(base_inverse_[r], base_inverse_[r] + 6, w + index(r, 0));
  for (int i = 6; i < n; ++i) {
    double* __restrict row = w + index(i, 0);
    const double* __restrict lower = f + index(i, 0);
    for (int j = parent_[at(i)]; j >= 6; j = parent_[at(j)]) {
      const double lij = lower[j];
      const double* __restrict above = w + index(j, 0);
      for (int c = j; c >= 6; c = parent_[at(c)]) row[c] -= lij * above[c];
      for (int c = 0; c < 6; ++c) row[c] -= lij * above[c];
    }
    subtract_product(lower, base_inverse_, row);
    const double reciprocal = 1.0 / lower[i];
    for (int c = parent_[at(i)]; c >= 6; c = parent_[at(c)]) row[c] *= reciprocal;
    for (int c = 0; c < 6; ++c) row[c] *= reciprocal;
    row[i] = reciprocal;
  }
  return true;
}

void MultibodyMassMatrix::solve(const double* force, double* out) const {
  // M^-1 = L^-1 L^-T = W W^T: g = W^T force, kept in `out`, then out = W g from the last
  // row up (row i reads g_c only for c <= i).
  const double* w = inverse_lower_.data();
  for (int c = 0; c < size_; ++c) {
    double value = 0.0;
    for (int i = c; i < size_; ++i) value += w[index(i, c)] * force[i];
    out[c] = value;
  }
  for (int i = size_ - 1; i >= 0; --i) {
    double value = 0.0;
    for (int c = 0; c <= i; ++c) value += w[index(i, c)] * out[c];
    out[i] = value;
  }
}

void MultibodyMassMatrix::contact_row(int link, const btVector3& point, const btVector3& direction,
                                      double* jacobian, double* unit) const {
  const int n = size_;
  // Bullet's own base columns: (point - c_0) x direction, then direction.
  const btVector3 arm = (point - base_centre_).cross(direction);
  for (int c = 0; c < 3; ++c) {
    jacobian[c] = arm[c];
    jacobian[3 + c] = direction[c];
  }
  std::fill(jacobian + 6, jacobian + n, 0.0);
  const int last = last_column_[at(link + 1)];
  for (int c = last; c >= 6; c = parent_[at(c)]) {
    jacobian[c] = direction.dot(linear_[at(c)]) + arm.dot(angular_[at(c)]);
  }
  // M^-1 J^T = W (W^T J^T). J is non-zero only on the link's column chain and the base's
  // six, and W_ic only where c is above i: so g = W^T J^T is non-zero only on the chain
  // and the base too, and each sum runs over those columns.
  const double* __restrict w = inverse_lower_.data();
  // The joints' part of g is kept in `unit` (overwritten from the last row up, as row i
  // reads g_c only for c <= i); the base's in `base`.
  double* g = unit;
  std::fill(g + 6, g + n, 0.0);
  double base[6] = {0, 0, 0, 0, 0, 0};
  for (int i = last; i >= 6; i = parent_[at(i)]) {
    const double* __restrict row = w + index(i, 0);
    for (int c = i; c >= 6; c = parent_[at(c)]) g[c] += row[c] * jacobian[i];
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) base[c] += row[c] * jacobian[i];
  }
  const Block& block = base_inverse_;
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
#pragma GCC unroll 6
    for (int c = 0; c <= i; ++c) base[c] += block[i][c] * jacobian[i];
  }
  for (int i = n - 1; i >= 6; --i) {
    const double* __restrict row = w + index(i, 0);
    double value = 0.0;
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) value += row[c] * base[c];
    for (int c = i; c >= 6; c = parent_[at(c)]) value += row[c] * g[c];
    g[i] = value;
  }
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
    double value = 0.0;
#pragma GCC unroll 6
    for (int c = 0; c <= i; ++c) value += block[i][c] * base[c];
    unit[i] = value;
  }
}

}  // namespace wmr

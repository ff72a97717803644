#include "sim/bullet/multibody_mass_matrix.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>

namespace wmr {

bool MultibodyMassMatrix::covers(const btMultiBody& body) {
  if (body.isBaseStaticOrKinematic()) return false;
  for (int i = 0; i < body.getNumLinks(); ++i) {
    if (body.isLinkAndAllAncestorsKinematic(i)) return false;
  }
  return true;
}

bool MultibodyMassMatrix::update(const btMultiBody& body) {
  const int links = body.getNumLinks();
  size_ = body.getNumDofs() + 6;
  const auto entries = static_cast<std::size_t>(size_ * size_);
  mass_.assign(entries, 0.0);
  factor_.assign(entries, 0.0);
  rotation_.resize(static_cast<std::size_t>(links + 1));
  centre_.resize(static_cast<std::size_t>(links + 1));
  // Bullet keeps the base's world-to-base rotation and each link's parent-to-link one.
  rotation_[0] = btMatrix3x3(body.getWorldToBaseRot()).transpose();
  centre_[0] = body.getBasePos();
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const auto self = static_cast<std::size_t>(i + 1);
    const auto parent = static_cast<std::size_t>(link.m_parent + 1);
    rotation_[self] = rotation_[parent] * btMatrix3x3(link.m_cachedRotParentToThis).transpose();
    centre_[self] = centre_[parent] + rotation_[self] * link.m_cachedRVector;
  }

  for (int b = 0; b <= links; ++b) {
    const auto self = static_cast<std::size_t>(b);
    const btVector3 from_base = centre_[self] - centre_[0];
    columns_.clear();
    angular_.clear();
    linear_.clear();
    for (int k = 0; k < 3; ++k) {
      btVector3 axis(0, 0, 0);
      axis[k] = 1.0;
      columns_.push_back(k);
      angular_.push_back(axis);
      linear_.push_back(axis.cross(from_base));
      columns_.push_back(3 + k);
      angular_.push_back(btVector3(0, 0, 0));
      linear_.push_back(axis);
    }
    for (int j = b - 1; j >= 0; j = body.getLink(j).m_parent) {  // b and its ancestors
      const btMultibodyLink& link = body.getLink(j);
      const auto at = static_cast<std::size_t>(j + 1);
      for (int dof = 0; dof < link.m_dofCount; ++dof) {
        const btVector3 top = rotation_[at] * link.getAxisTop(dof);
        columns_.push_back(6 + link.m_dofOffset + dof);
        angular_.push_back(top);
        linear_.push_back(rotation_[at] * link.getAxisBottom(dof) +
                          top.cross(centre_[self] - centre_[at]));
      }
    }
    const double mass = b == 0 ? body.getBaseMass() : body.getLink(b - 1).m_mass;
    const btVector3& principal =
        b == 0 ? body.getBaseInertia() : body.getLink(b - 1).m_inertiaLocal;
    const btMatrix3x3& rotation = rotation_[self];
    inertia_angular_.clear();
    for (const btVector3& w : angular_) {
      inertia_angular_.push_back(rotation * (principal * (rotation.transpose() * w)));
    }
    for (std::size_t p = 0; p < columns_.size(); ++p) {
      for (std::size_t q = p; q < columns_.size(); ++q) {
        const double value =
            angular_[p].dot(inertia_angular_[q]) + mass * linear_[p].dot(linear_[q]);
        mass_[index(columns_[p], columns_[q])] += value;
        if (columns_[p] != columns_[q]) mass_[index(columns_[q], columns_[p])] += value;
      }
    }
  }

  // Cholesky, M = L L^T, right-looking (each column's updates are independent of one
  // another, not one long chain of dependent steps), keeping each pivot's reciprocal.
  factor_ = mass_;
  for (int j = 0; j < size_; ++j) {
    const double diagonal = factor_[index(j, j)];
    if (!(diagonal > 0.0)) return false;
    const double reciprocal = 1.0 / std::sqrt(diagonal);
    factor_[index(j, j)] = reciprocal;
    for (int i = j + 1; i < size_; ++i) factor_[index(i, j)] *= reciprocal;
    for (int i = j + 1; i < size_; ++i) {
      const double lij = factor_[index(i, j)];
      for (int k = j + 1; k <= i; ++k) factor_[index(i, k)] -= lij * factor_[index(k, j)];
    }
  }
  // W = L^-1 row by row, all its columns at once; then M^-1 = W^T W. A row's M^-1 J^T is
  // then one product rather than two triangular solves.
  lower_inverse_.assign(entries, 0.0);
  for (int i = 0; i < size_; ++i) {
    double* row = &lower_inverse_[index(i, 0)];
    row[i] = 1.0;
    for (int k = 0; k < i; ++k) {
      const double lik = factor_[index(i, k)];
      const double* above = &lower_inverse_[index(k, 0)];
      for (int c = 0; c <= k; ++c) row[c] -= lik * above[c];
    }
    const double reciprocal = factor_[index(i, i)];
    for (int c = 0; c <= i; ++c) row[c] *= reciprocal;
  }
  inverse_.assign(entries, 0.0);
  for (int i = 0; i < size_; ++i) {
    const double* row = &lower_inverse_[index(i, 0)];
    for (int a = 0; a <= i; ++a) {
      double* out = &inverse_[index(a, 0)];
      for (int b = 0; b <= a; ++b) out[b] += row[a] * row[b];
    }
  }
  for (int a = 0; a < size_; ++a) {
    for (int b = 0; b < a; ++b) inverse_[index(b, a)] = inverse_[index(a, b)];
  }
  return true;
}

void MultibodyMassMatrix::solve(const double* force, double* out) const {
  for (int i = 0; i < size_; ++i) {
    const double* row = &inverse_[index(i, 0)];
    double value = 0.0;
    for (int k = 0; k < size_; ++k) value += row[k] * force[k];
    out[i] = value;
  }
}

}  // namespace wmr

// A SMPL+H- or SMPL-X-layout body the tests build from strider's neutral
// body (the licensed models cannot ship): the 22 body joints and their
// correctives as they are, the middle finger's first joint regressed
// exactly where the neutral body's hand joint is, the other fingers at hand
// vertices spread out from it, each hand vertex skinned to its nearest
// finger joint, shapes doubled to 16 (or SMPL-X's 10 + 10 expressions), no
// shape names (an official model's shape space). With `correctives`, small
// made-up pose correctives for every joint (the neutral body has none).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "body/body_model.h"
#include "body/neutral_body.h"

namespace strider::test {

inline BodyModel make_family_body(BodyFamily family, bool correctives = false) {
  const BodyModel n = generate_neutral_body();
  const BodyLayout& l = body_layout(family);
  const int J = l.joints(), V = n.vertices();
  BodyModel b;
  b.family = family;
  b.parents = l.parents;
  b.v_template = n.v_template;
  b.faces = n.faces;
  b.source = "test " + l.name;
  const MatrixXdR rest = n.j_regressor * n.v_template;
  b.j_regressor = MatrixXdR::Zero(J, V);
  b.j_regressor.topRows(22) = n.j_regressor.topRows(22);
  b.weights = MatrixXdR::Zero(V, J);
  b.weights.leftCols(22) = n.weights.leftCols(22);
  for (int side = 0; side < 2; ++side) {
    const int hand = side == 0 ? kLHand : kRHand;
    std::vector<int> fingers;
    for (int j = 22; j < J; ++j)
      if (l.names[size_t(j)][0] == (side == 0 ? 'l' : 'r') && l.names[size_t(j)] != "l_eye" && l.names[size_t(j)] != "r_eye")
        fingers.push_back(j);
    // The hand's vertices, farthest from the hand joint first: the finger joints sit on them.
    std::vector<int> verts;
    for (int v = 0; v < V; ++v)
      if (n.weights(v, hand) > 0.5) verts.push_back(v);
    auto dist = [&](int v) { return (n.v_template.row(v) - rest.row(hand)).norm(); };
    std::sort(verts.begin(), verts.end(), [&](int a, int c) { return dist(a) > dist(c); });
    std::vector<Eigen::Vector3d> at(static_cast<size_t>(J));
    for (size_t k = 0; k < fingers.size(); ++k) {
      const int j = fingers[k];
      if (j == l.hand[side]) {
        b.j_regressor.row(j) = n.j_regressor.row(hand);
      } else {
        b.j_regressor(j, verts[(k * verts.size()) / (fingers.size() + 1)]) = 1.0;
      }
      at[size_t(j)] = (b.j_regressor.row(j) * n.v_template).transpose();
    }
    for (int v = 0; v < V; ++v) {
      if (n.weights(v, hand) == 0) continue;
      int best = fingers[0];
      for (int j : fingers)
        if ((n.v_template.row(v).transpose() - at[size_t(j)]).norm() < (n.v_template.row(v).transpose() - at[size_t(best)]).norm())
          best = j;
      b.weights(v, best) += n.weights(v, hand);
    }
  }
  if (family == BodyFamily::SmplX) {  // jaw and eyes: on the head, no vertices of their own
    for (int j = 22; j < 25; ++j) b.j_regressor.row(j) = n.j_regressor.row(kHeadS);
  }
  const int extra = family == BodyFamily::SmplX ? 20 : 16;  // SMPL-X: 10 shapes and 10 expressions
  b.shapedirs = MatrixXdR::Zero(n.shapedirs.rows(), extra);
  for (int k = 0; k < extra; ++k) b.shapedirs.col(k) = n.shapedirs.col(k % n.shapes()) * (k < n.shapes() ? 1.0 : 0.5);
  if (correctives) {
    b.posedirs.resize(3 * V, 9 * (J - 1));
    for (Eigen::Index r = 0; r < b.posedirs.rows(); ++r)
      for (Eigen::Index c = 0; c < b.posedirs.cols(); ++c) b.posedirs(r, c) = 1e-3 * std::sin(0.37 * double(r) + 1.3 * double(c));
  }
  return b;
}

}  // namespace strider::test

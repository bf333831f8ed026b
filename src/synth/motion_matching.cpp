#include "synth/motion_matching.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/error.h"
#include "core/math.h"

namespace strider {

namespace {
constexpr int kPoseJoints[4] = {3, 4, 7, 8};  // l_heel, l_toe, r_heel, r_toe
}  // namespace

void MotionMatcher::pose_part(const float* row, const float* prev, float* out) const {
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 3; ++k) out[j * 3 + k] = row[3 + kPoseJoints[j] * 3 + k];
  for (int h = 0; h < 2; ++h)  // heel velocities (m/frame)
    for (int k = 0; k < 3; ++k) {
      int c = 3 + kPoseJoints[h * 2] * 3 + k;
      out[12 + h * 3 + k] = row[c] - prev[c];
    }
}

MotionMatcher::MotionMatcher(const std::vector<DatasetClip>& clips, const std::vector<int>& which, MatchingOptions o) : o_(o) {
  std::vector<MatrixF> poses, fed;
  for (int mirrored = 0; mirrored < 2; ++mirrored)
    for (int id : which) {
      const Features& f = clips.at(size_t(id)).features;
      if (f.frames() < 2 * o_.search_every) continue;
      MatrixF raw(f.frames(), kFeatures);
      for (int t = 0; t < f.frames(); ++t)
        for (int k = 0; k < kFeatures; ++k) raw(t, k) = float(f.row(t)[k]);
      Features regen = f;
      set_feature_contacts(regen, regenerated_contacts(f));
      MatrixF in(f.frames(), kFeatures);
      for (int t = 0; t < f.frames(); ++t)
        for (int k = 0; k < kFeatures; ++k) in(t, k) = float(regen.row(t)[k]);
      if (mirrored) {
        mirror_features(raw);
        mirror_features(in);
      }
      poses.push_back(std::move(raw));
      fed.push_back(std::move(in));
    }
  Eigen::Index total = 0;
  for (auto& p : poses) total += p.rows();
  if (total == 0) fail(Where{"", 0, "motion matching"}, "no clips for the database");
  db_.resize(total, kFeatures);
  keys_.resize(total, kQueryDims);
  next_ok_.resize(size_t(total));
  Eigen::Index r = 0;
  for (size_t c = 0; c < poses.size(); ++c) {
    const MatrixF &p = poses[c], &in = fed[c];
    const int len = int(p.rows());
    db_.middleRows(r, len) = p;
    for (int t = 0; t < len; ++t, ++r) {
      float* key = keys_.row(r).data();
      int q = 0;
      for (int i = 0; i < kControlTaps; ++i)
        for (int k = 0; k < 3; ++k) key[q++] = in(std::min(t + i * kTapStep, len - 1), kFeatVelX + k);
      for (int i = 0; i < kContactTaps; ++i)
        for (int j = 0; j < 4; ++j) key[q++] = in(std::min(t + i * kTapStep, len - 1), kFeatContacts + j);
      pose_part(p.row(t).data(), p.row(std::max(t - 1, 0)).data(), key + q);
      next_ok_[size_t(r)] = len - 1 - t;
    }
  }
  // Standardize and weight: the search is then a plain squared distance.
  scale_.resize(kQueryDims);
  for (int d = 0; d < kQueryDims; ++d) {
    double mean = keys_.col(d).cast<double>().mean();
    double var = (keys_.col(d).cast<double>().array() - mean).square().mean();
    double w = d < 15 ? o_.control_weight : d < 27 ? o_.contact_weight : o_.pose_weight;
    scale_[size_t(d)] = float(w / std::max(std::sqrt(var), 1e-3));
    keys_.col(d) *= scale_[size_t(d)];
  }
  norm_no_pose_ = keys_.leftCols(kQueryDims - kPoseDims).rowwise().squaredNorm();
  norm_all_ = norm_no_pose_ + keys_.rightCols(kPoseDims).rowwise().squaredNorm();
}

int MotionMatcher::nearest(const std::vector<float>& query, bool with_pose) const {
  // ‖k − q‖² = ‖k‖² − 2 k·q + ‖q‖²: one matrix-vector product over the database.
  const int dims = with_pose ? kQueryDims : kQueryDims - kPoseDims;
  Eigen::Map<const Eigen::VectorXf> qv(query.data(), dims);
  Eigen::VectorXf dist = (with_pose ? norm_all_ : norm_no_pose_) - 2.f * (keys_.leftCols(dims) * qv);
  int best = -1;
  float best_d = std::numeric_limits<float>::max();
  for (Eigen::Index r = 0; r < dist.size(); ++r)
    if (dist[r] < best_d && next_ok_[size_t(r)] >= o_.search_every) {
      best_d = dist[r];
      best = int(r);
    }
  return best;
}

Features MotionMatcher::synthesize(const MatrixF& control, const Contacts& contacts, int* searches) const {
  const int n = int(control.rows());
  STRIDER_CHECK(int(contacts.size()) == n, "one contact frame per control frame");
  Features out;
  out.fps = 60;
  out.values.assign(size_t(n) * kFeatures, 0.0);
  std::vector<float> query(kQueryDims), offset(63, 0.f);
  int cur = -1, age = o_.blend, count = 0;
  // How much of a jump's offset is left `since` frames after it; blend 0 is
  // hard cuts (it was 0 / 0 = NaN in every joint).
  auto fade = [&](int since) { return o_.blend > 0 ? 1 - smoothstep(double(since) / o_.blend) : 0.0; };
  // The query saturates at the database's control range: a request beyond
  // it matches the fastest frames there are, and overflows nothing.
  float lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = db_.col(kFeatVelX + k).minCoeff();
    hi[k] = db_.col(kFeatVelX + k).maxCoeff();
  }
  auto asked = [&](int t, int k) {
    float v = control(std::min(t, n - 1), k);
    return std::isfinite(v) ? std::clamp(v, lo[k], hi[k]) : 0.f;
  };
  for (int t = 0; t < n; ++t) {
    int next = cur + 1;
    bool due = cur < 0 || t % o_.search_every == 0 || next_ok_[size_t(cur)] == 0;
    if (due) {
      int q = 0;
      for (int i = 0; i < kControlTaps; ++i)
        for (int k = 0; k < 3; ++k, ++q) query[size_t(q)] = asked(t + i * kTapStep, k) * scale_[size_t(q)];
      for (int i = 0; i < kContactTaps; ++i)
        for (int j = 0; j < 4; ++j, ++q)
          query[size_t(q)] = float(contacts[size_t(std::min(t + i * kTapStep, n - 1))][size_t(j)]) * scale_[size_t(q)];
      bool with_pose = cur >= 0 && next_ok_[size_t(cur)] > 0;
      if (with_pose) {
        pose_part(db_.row(next).data(), db_.row(cur).data(), query.data() + q);
        for (int d = 0; d < kPoseDims; ++d) query[size_t(q + d)] *= scale_[size_t(q + d)];
      }
      int best = nearest(query, with_pose);
      ++count;
      bool continuation = with_pose && best >= next - 3 && best <= next + 3 && best - next <= next_ok_[size_t(next)] &&
                          next - best <= next_ok_[size_t(best)];
      if (cur < 0) {
        next = best;
      } else if (!continuation) {
        // Offset blending: where the old stream would have been, minus the new one.
        double keep = fade(age);
        const int from = next_ok_[size_t(cur)] > 0 ? next : cur;
        for (int k = 0; k < 63; ++k) offset[size_t(k)] = db_(from, 3 + k) + float(keep) * offset[size_t(k)] - db_(best, 3 + k);
        age = 0;
        next = best;
      }
    }
    cur = next;
    double keep = fade(age);
    double* row = out.row(t);
    for (int k = 0; k < 63; ++k) row[3 + k] = db_(cur, 3 + k) + keep * offset[size_t(k)];
    for (int k = 0; k < 3; ++k) row[kFeatVelX + k] = control(t, k);
    for (int j = 0; j < 4; ++j) row[kFeatContacts + j] = db_(cur, kFeatContacts + j);
    ++age;
  }
  if (searches) *searches = count;
  return out;
}

}  // namespace strider

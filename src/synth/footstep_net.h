// FootstepNet (thesis §3.3.2, eq. 3.4): two 1-D convolutions over time from
// the control signal C (3 channels: features [66:69]) to the footstep
// parameters Γ (5: τ_lh, τ_lt, τ_rh, τ_rt, Δω), both normalized per channel.
//   h = ReLU(Conv1d_{3→hidden, width1}(C)),  Γ = Conv1d_{hidden→5, width2}(h)
// The thesis gives widths 5 and 3; Holden 2016 used 65 and 45.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "nn/conv1d.h"
#include "synth/dataset.h"
#include "synth/footsteps.h"
#include "synth/training_loop.h"

namespace strider {

// The `format` metadata of these files.
inline constexpr const char* kFootstepFileFormat = "strider-footstepnet-1";

struct FootstepNetConfig {
  int hidden = 64, width1 = 5, width2 = 3;
};

class FootstepNet {
 public:
  explicit FootstepNet(FootstepNetConfig config);
  void init(uint64_t seed);
  struct Work {  // the working state of one pass
    nn::Conv1d<float>::Cache c1, c2;
    MatrixF h, a, da, dh;
  };
  // x (B·T, 3) normalized control → y (B·T, 5) normalized Γ.
  void forward(const MatrixF& x, int batch, MatrixF& y, Work& w) const;
  void backward(const MatrixF& dy, int batch, Work& w);  // after forward on `w`
  std::vector<nn::Param<float>*> params() { return {&c1_.weight, &c1_.bias, &c2_.weight, &c2_.bias}; }
  nlohmann::json config() const;
  // Raw control (m/frame, m/frame, rad/frame) of one clip → Γ per frame.
  FootstepParams predict(const MatrixF& control) const;

  Normalization in_norm, out_norm;  // control (3) and Γ (5)

 private:
  FootstepNetConfig c_;
  nn::Conv1d<float> c1_, c2_;
};

// Control (N, 3) and Γ (N, 5) of a clip, from its features.
MatrixF control_rows(const Features& f);
MatrixF footstep_rows(const Features& f, const FootstepOptions& options = {});

struct FootstepTraining {
  FootstepNetConfig config;
  int epochs = 150, batch = 32, patience = 20;
  double lr = 1e-3;
  uint64_t seed = 1;
  std::filesystem::path out;
  nlohmann::json info;
};
struct FootstepTrainResult : TrainingOutcome {};
// Trains on the clips with role "train", stops early on "validation", writes `out`.
FootstepTrainResult train_footstep_net(const std::vector<DatasetClip>& clips, const Split& split, const FootstepTraining& t);

// Share of foot-joint frames where the square waves of the predicted Γ
// (phase aligned once per clip) agree with the detected contacts, over the
// clips with `role`; `frames` receives the frame count.
double footstep_net_agreement(const FootstepNet& net, const std::vector<DatasetClip>& clips, const Split& split, const std::string& role,
                              long* frames = nullptr);

void save_footstep_net(const std::filesystem::path& path, FootstepNet& net, const nlohmann::json& info);
FootstepNet load_footstep_net(const std::filesystem::path& path);

}  // namespace strider

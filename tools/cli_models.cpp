#include "tools/cli_models.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/parallel.h"
#include "core/safetensors.h"
#include "core/text.h"
#include "motion/features.h"
#include "shot/any_motion.h"
#include "shot/eval_report.h"
#include "shot/synthesis_report.h"
#include "synth/control_mapper_file.h"
#include "synth/dataset_sources.h"
#include "synth/footstep_net.h"
#include "synth/mapper_training.h"
#include "synth/model_file.h"
#include "synth/model_registry.h"
#include "synth/synthesizer.h"
#include "synth/time_reversal.h"
#include "synth/training_run.h"
#include "tools/cli_flags.h"
#include "tools/cli_synth.h"

namespace strider::cli {

namespace {

const Split kDefaultSplit;  // one object: its sets' iterators must come from the same set
// eval holds out the default validation subjects too: motion matching's
// database is the training subjects alone, as in training.
const std::vector<std::string> kDefaultValidation{kDefaultSplit.validation.begin(), kDefaultSplit.validation.end()};

struct TrainArgs {
  std::string kind, data = "../shared/mocap/cmu", out, checkpoint;
  std::vector<std::string> skeleton_for{"35=09.asf"};
  std::vector<std::string> validation{kDefaultSplit.validation.begin(), kDefaultSplit.validation.end()};
  std::vector<std::string> test{kDefaultSplit.test.begin(), kDefaultSplit.test.end()};
  int epochs = 300, batch = 32, patience = 25, seed = 1;
  double lr = 0, weight_decay = 0, clip = 1.0;
  int hidden = 64, width1 = 5, width2 = 3;
  std::string autoencoder;
  int context = 12;
  double l2 = 1e-4, mapper_sigma = 4, constraint_loss = 0;
  std::vector<std::string> constraint_weights;
  bool no_mirror = false, resume = false, reversed_walks = false, mask_padding = false;
  bool split_given = false;  // --validation-subjects or --test-subjects on the command line
  int run_repeats = 1;
  // The model kinds' config fields as given on the command line (model_registry.h):
  // key → text, and the option each came from.
  std::map<std::string, std::string> field_text;
  std::map<std::string, CLI::Option*> field_option;
};

// --skeleton-for SUBJECT=FILE.asf pairs.
DatasetOptions dataset_options(const std::vector<std::string>& skeleton_for) {
  DatasetOptions o;
  o.read_clip = [](const std::filesystem::path& p, const LoadOptions& lo) { return load_any_motion(p, lo); };  // AMASS too
  for (const std::string& kv : skeleton_for) {
    size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
      fail(Where{"", 0, "--skeleton-for"}, "expected SUBJECT=FILE.asf, found '" + kv + "'");
    o.skeleton_for_subject[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return o;
}

// One option per config field of the registered kinds (model_registry.h), in
// a group per kind; a field two kinds share is one option, in the first's group.
void add_model_field_options(CLI::App& train, TrainArgs& a) {
  for (const ModelKind& kind : model_kinds()) {
    CLI::Option_group* group = nullptr;
    for (const ConfigField& f : kind.fields) {
      if (a.field_option.count(f.key)) continue;
      if (!group) group = train.add_option_group(kind.label + " (" + kind.name + ")");
      std::string defaults;
      for (const ModelKind& k : model_kinds())
        for (const ConfigField& g : k.fields)
          if (g.key == f.key)
            defaults += (defaults.empty() ? "" : ", ") + k.name + " " +
                        (g.fallback.is_string() ? g.fallback.get<std::string>() : g.fallback.dump());
      std::string flag = f.key;
      std::replace(flag.begin(), flag.end(), '_', '-');
      std::string& text = a.field_text[f.key];
      CLI::Option* o;
      if (f.type == ConfigField::Type::Flag) {
        const bool on = f.fallback.get<bool>();
        o = group->add_flag_callback((on ? "--no-" : "--") + flag, [&text, on] { text = on ? "false" : "true"; },
                                     (on ? "off: " : "on: ") + f.help);
      } else {
        std::string help = f.help + " (default: " + defaults + ")";
        if (f.type == ConfigField::Type::Choice) {
          std::string list;
          for (const std::string& c : f.choices) list += (list.empty() ? "" : ", ") + c;
          help = f.help + ": " + list + " (default: " + defaults + ")";
        }
        const char* type = f.type == ConfigField::Type::Count ? "INT" : f.type == ConfigField::Type::Number ? "NUMBER" : "NAME";
        o = group->add_option("--" + flag, text, help)->type_name(type);
      }
      a.field_option[f.key] = o;
    }
  }
}

std::string join_args(int argc, char** argv) {
  std::string s = "strider";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

// The split: a dataset description's own (synth/dataset_sources.h), else the
// subjects on the command line. A description with subjects given as well
// fails: two splits would disagree about what was held out.
Split split_for(const std::string& data, const std::vector<std::string>& validation, const std::vector<std::string>& test,
                bool given) {
  if (is_dataset_description(data)) {
    if (given)
      fail(Where{data, 0, "--test-subjects"}, "a dataset description names its own split (validation and test of each [[source]])");
    return split_of(read_dataset_description(data));
  }
  Split split;
  split.validation = {validation.begin(), validation.end()};
  split.test = {test.begin(), test.end()};
  return split;
}

// The training clips, and with --reversed-walks every walk among them played backwards.
std::vector<DatasetClip> training_clips(const TrainArgs& a) {
  std::vector<DatasetClip> clips = load_clips(a.data, dataset_options(a.skeleton_for));
  if (!a.reversed_walks) return clips;
  std::vector<DatasetClip> reversed = reversed_walks(clips);
  log_info("adding " + std::to_string(reversed.size()) + " walks played backwards (--reversed-walks) to " + std::to_string(clips.size()) +
           " clips");
  clips.insert(clips.end(), reversed.begin(), reversed.end());
  return clips;
}

void run_train_footsteps(const TrainArgs& a, const std::string& command) {
  std::vector<DatasetClip> clips = training_clips(a);
  const Split split = split_for(a.data, a.validation, a.test, a.split_given);
  FootstepTraining t;
  t.config = {a.hidden, a.width1, a.width2};
  t.epochs = a.epochs;
  t.batch = a.batch;
  t.patience = a.patience;
  t.lr = a.lr > 0 ? a.lr : 1e-3;
  t.seed = uint64_t(a.seed);
  t.out = a.out;
  if (t.out.extension() != ".safetensors") t.out += ".safetensors";
  t.info = {{"data", a.data}, {"command", command}, {"seed", a.seed}};
  t.info.update(describe_split(clips, split, a.data));
  FootstepTrainResult r = train_footstep_net(clips, split, t);
  FootstepNet net = load_footstep_net(t.out);
  nlohmann::json info = t.info;
  info["epoch"] = r.best_epoch;
  info["validation_loss"] = r.best_validation;
  info["training_seconds"] = r.seconds;
  char buf[320];
  std::snprintf(
      buf, sizeof buf,
      "wrote %s: best validation loss %.4f at epoch %d of %d, %.1f s; contacts from its square waves agree with the detected ones on",
      t.out.string().c_str(), r.best_validation, r.best_epoch, r.epochs_run, r.seconds);
  std::string line = buf;
  for (const char* role : {"train", "validation", "test"}) {
    long frames = 0;
    double agree = footstep_net_agreement(net, clips, split, role, &frames);
    info["agreement"][role] = agree;
    std::snprintf(buf, sizeof buf, " %s %.1f %%", role, 100 * agree);
    line += buf;
  }
  save_footstep_net(t.out, net, info);
  log_info(line);
}

void run_train_mapper(const TrainArgs& a, const std::string& command) {
  if (a.autoencoder.empty()) fail(Where{"", 0, "--autoencoder"}, "train mapper needs the frozen autoencoder's weights");
  std::vector<DatasetClip> clips = training_clips(a);
  const Split split = split_for(a.data, a.validation, a.test, a.split_given);
  MapperTraining t;
  t.autoencoder = a.autoencoder;
  t.out = a.out;
  if (t.out.extension() != ".safetensors") t.out += ".safetensors";
  t.context = a.context;
  t.latent_sigma = a.mapper_sigma;
  t.constraint_loss = a.constraint_loss;
  t.mask_padding = a.mask_padding;
  t.run_repeats = a.run_repeats;
  for (const std::string& item : a.constraint_weights)
    if (!set_constraint_weight(t.constraint_weights, item))
      fail(Where{"", 0, "--constraint-weight"}, "expected TERM=WEIGHT (a number >= 0), got '" + item + "'");
  t.epochs = a.epochs;
  t.batch = a.batch;
  t.patience = a.patience;
  t.lr = a.lr > 0 ? a.lr : 1e-4;
  t.weight_decay = a.l2;
  t.clip_norm = a.clip;
  t.seed = uint64_t(a.seed);
  t.mirror = !a.no_mirror;
  t.info = {{"data", a.data},
            {"command", command},
            {"seed", a.seed},
            {"lr", t.lr},
            {"l2", t.weight_decay},
            {"constraint_loss", t.constraint_loss},
            {"mask_padding", t.mask_padding},
            {"run_repeats", t.run_repeats},
            {"constraint_weights", a.constraint_weights},
            {"threads", thread_count()}};
  t.info.update(describe_split(clips, split, a.data));
  MapperTrainResult r = train_control_mapper(clips, split, t);
  MapperFile f = load_control_mapper(t.out);
  f.info["training_seconds"] = r.seconds;
  f.info["epochs_run"] = r.epochs_run;
  f.info["windows_per_second"] = r.windows_per_second;
  save_control_mapper(t.out, f.mapper, f.autoencoder, f.info);
  char buf[320];
  std::snprintf(buf, sizeof buf, "wrote %s: best validation loss %.5f at epoch %d of %d, %.1f min, %.1f windows/s", t.out.string().c_str(),
                r.best_validation, r.best_epoch, r.epochs_run, r.seconds / 60, r.windows_per_second);
  log_info(buf);
}

void run_train(const TrainArgs& a, const std::string& command) {
  if (a.kind == "footsteps") return run_train_footsteps(a, command);
  if (a.kind == "mapper") return run_train_mapper(a, command);
  if (a.reversed_walks) fail(Where{"", 0, "--reversed-walks"}, "only footsteps and mapper train on reversed walks");
  TrainingRun run;
  run.data = a.data;
  run.data_options = dataset_options(a.skeleton_for);
  run.split = split_for(a.data, a.validation, a.test, a.split_given);
  const ModelKind& kind = *find_model_kind(a.kind);
  nlohmann::json given = nlohmann::json::object();
  for (const auto& [key, option] : a.field_option) {
    if (option->count() == 0) continue;
    const ConfigField* field = nullptr;
    for (const ConfigField& f : kind.fields) field = f.key == key ? &f : field;
    if (!field) fail(Where{"", 0, option->get_name()}, "not an option of " + kind.name + " (" + kind.label + ")");
    given[key] = field_value_from_text(*field, a.field_text.at(key), Where{"", 0, option->get_name()});
  }
  const nlohmann::json model = complete_config(kind, given, [&](const std::string& key) {
    auto it = a.field_option.find(key);
    return Where{"", 0, it == a.field_option.end() ? key : it->second->get_name()};
  });
  run.train.model = model;
  run.train.out = a.out;
  if (run.train.out.extension() != ".safetensors") run.train.out += ".safetensors";
  run.train.checkpoint = a.checkpoint;
  run.train.epochs = a.epochs;
  run.train.batch = a.batch;
  run.train.patience = a.patience;
  run.train.lr = a.lr > 0 ? a.lr : kind.learning_rate;
  run.train.weight_decay = a.weight_decay;
  run.train.clip_norm = a.clip;
  run.train.seed = uint64_t(a.seed);
  run.train.mirror = !a.no_mirror;
  run.train.resume = a.resume;
  run.command = command;
  TrainResult r = run_training(run);
  char buf[320];
  std::snprintf(buf, sizeof buf, "wrote %s: best validation loss %.5f at epoch %d of %d, %.1f min, %.1f windows/s",
                run.train.out.string().c_str(), r.best_validation, r.best_epoch, r.epochs_run, r.seconds / 60, r.windows_per_second);
  log_info(buf);
}

struct EvalArgs {
  std::string data, models = "models", out = "renders/eval";
  std::vector<std::string> weights, skeleton_for{"35=09.asf"};
  std::vector<std::string> test{kDefaultSplit.test.begin(), kDefaultSplit.test.end()};
  int figure_window = -1, figure_clip = -1;
  double latent_sigma = 0;
  int hop = SynthesisOptions{}.hop, overlap = SynthesisOptions{}.overlap;
  bool lock_feet = true, time_reverse = false;
  ConstrainOptions constrain;
  PaceScaledSigma latent_pace;
  bool phase_from_control = true;
  std::string synthesis = "auto";
  std::string cmu = "../shared/mocap/cmu";  // its test subjects are evaluated, its training ones form the nn database
  bool split_given = false;                  // --test-subjects on the command line
};

// Control → motion on the same clips: every pipeline whose files are in
// --models, and motion matching over the training subjects.
// Returns the control → motion Markdown ("" when it did not run).
std::string run_synthesis_eval(const EvalArgs& a, const EvalData& data) {
  SynthesizerPaths paths;
  paths.models = a.models;
  paths.data = a.cmu;
  paths.data_options = dataset_options(a.skeleton_for);
  paths.split = split_for(a.cmu, kDefaultValidation, a.test, a.split_given);
  std::error_code ec;
  if (!std::filesystem::exists(paths.models / "footsteps.safetensors", ec)) {
    if (a.synthesis == "on") fail(Where{(paths.models / "footsteps.safetensors").string(), 0, "--synthesis"}, "no FootstepNet here");
    log_info("no " + (paths.models / "footsteps.safetensors").string() + ": skipping the control → motion evaluation");
    return "";
  }
  std::vector<DatasetClip> clips;
  for (int i : data.evaluated)
    if (data.clips[size_t(i)].features.frames() >= 60) clips.push_back(data.clips[size_t(i)]);
  std::vector<SynthesisEval> evals;
  // Normalized-unit errors are not in this table: unit statistics will do.
  Normalization norm{std::vector<float>(kFeatures, 0.f), std::vector<float>(kFeatures, 1.f)};
  for (const std::string& k : synthesizer_kinds()) {
    if (k != "nn" && !std::filesystem::exists(mapper_path(paths.models, k), ec)) continue;
    Synthesizer s(k, paths);
    log_info("synthesizing " + std::to_string(clips.size()) + " clips with " + s.label());
    SynthesisOptions so;
    so.extra_latent_sigma = a.latent_sigma;
    so.hop = a.hop;
    so.overlap = a.overlap;
    so.constrain = a.constrain;
    so.latent_pace = a.latent_pace;
    so.phase_from_control = a.phase_from_control;
    if (k != "nn" && so.constrain.enabled) {
      SynthesisOptions raw = so;  // the raw pipeline beside the constrained one
      raw.constrain.enabled = false;
      evals.push_back(evaluate_synthesizer(s, clips, norm, raw));
    }
    if (a.lock_feet) {
      auto [as_made, locked] = evaluate_synthesizer_and_locked(s, clips, norm, so);
      evals.push_back(std::move(as_made));
      evals.push_back(std::move(locked));
    } else {
      evals.push_back(evaluate_synthesizer(s, clips, norm, so));
    }
  }
  SynthesisReport r = write_synthesis_report(clips, evaluate_truth(clips), evals, a.out, a.figure_clip);
  std::printf("\n%s", r.markdown.c_str());
  std::string list;
  for (auto& f : r.files) list += " " + f.string();
  log_info("wrote" + list);
  return r.markdown;
}

void run_eval(const EvalArgs& a) {
  std::vector<std::filesystem::path> files;
  for (auto& w : a.weights) files.push_back(w);
  if (files.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(a.models, ec)) fail(Where{a.models, 0, "--models"}, "expected a folder of .safetensors weights");
    for (auto& e : std::filesystem::directory_iterator(a.models)) {
      std::string n = e.path().filename().string();
      if (e.path().extension() == ".safetensors" && n.find(".ckpt.") == std::string::npos && is_autoencoder_file(e.path()))
        files.push_back(e.path());
    }
    // Baselines first (the ConvAE), as in the thesis's table, then the registry's order.
    auto rank = [](const std::filesystem::path& p) {
      const std::vector<ModelKind>& kinds = model_kinds();
      for (size_t i = 0; i < kinds.size(); ++i)
        if (p.stem().string().rfind(kinds[i].name, 0) == 0) return int(i) - (kinds[i].baseline ? 1000 : 0);
      return int(kinds.size());
    };
    std::sort(files.begin(), files.end(), [&](auto& x, auto& y) { return rank(x) != rank(y) ? rank(x) < rank(y) : x < y; });
    if (files.empty() && a.synthesis != "only")
      fail(Where{a.models, 0, "--models"}, "no autoencoder weights (.safetensors) in this folder");
  }
  DatasetOptions dopt = dataset_options(a.skeleton_for);
  const Split split = split_for(a.cmu, kDefaultValidation, a.test, a.split_given);
  bool unseen = !a.data.empty();
  EvalData data = load_eval_data(unseen ? a.data : a.cmu, dopt, split, unseen);
  if (a.time_reverse) {
    keep_reversed_walks(data);
    log_info("evaluating " + std::to_string(data.evaluated.size()) + " walks played backwards (--time-reverse)");
  }
  std::vector<ModelEval> evals;
  for (auto& f : files) {
    if (a.synthesis == "only") break;
    log_info("evaluating " + f.string() + " on " + std::to_string(data.windows.count()) + " windows");
    evals.push_back(evaluate_model(f, data.windows));
  }
  std::string reconstruction;
  if (a.synthesis != "only") {
    EvalReport r = write_eval_report(data, evals, a.out, a.figure_window);
    std::printf("%s", r.markdown.c_str());
    reconstruction = r.markdown;
    std::string list;
    for (auto& f : r.files) list += " " + f.string();
    log_info("wrote" + list);
  }
  std::string synthesis = a.synthesis != "off" ? run_synthesis_eval(a, data) : "";
  // eval.md holds both tables, the worst clips included.
  if (!reconstruction.empty() && !synthesis.empty())
    write_file_atomic(std::filesystem::path(a.out) / "eval.md", reconstruction + "\n## Control → motion\n\n" + synthesis);
}

// `strider model info FILE`: what a weights file is and what it was trained
// on, from its own metadata (docs/models.md "Weights files").
void run_model_info(const std::filesystem::path& path) {
  const SafeTensors st = read_safetensors(path);
  auto meta = [&](const std::string& key) {
    auto it = st.metadata.find(key);
    return it == st.metadata.end() ? std::string() : it->second;
  };
  auto json_of = [&](const std::string& key) {
    const std::string text = meta(key);
    nlohmann::json j = text.empty() ? nlohmann::json::object() : nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) fail(Where{path.string(), 0, "__metadata__." + key}, "expected JSON");
    return j;
  };
  const std::string format = meta("format");
  if (format.rfind("strider-", 0) != 0)
    fail(Where{path.string(), 0, "__metadata__.format"},
         "not a strider weights file (expected strider-model-1, strider-controlmapper-1 or strider-footstepnet-1)");
  // Loaded as strider loads it: a description of a file that cannot be used would hide why.
  if (format == kModelFileFormat)
    load_model(path);
  else if (format == kMapperFileFormat)
    load_control_mapper(path);
  else if (format == kFootstepFileFormat)
    load_footstep_net(path);
  else
    fail(Where{path.string(), 0, "__metadata__.format"}, "unknown strider weights format '" + format + "' (expected " +
                                                              kModelFileFormat + ", " + kMapperFileFormat + " or " + kFootstepFileFormat + ")");
  int64_t parameters = 0;
  for (const auto& [name, t] : st.tensors)
    if (name.rfind("norm.", 0) != 0) parameters += t.count();
  const nlohmann::json config = json_of("config"), info = json_of("info");
  std::printf("%s: %s, %s, %lld values in %zu tensors\n", path.string().c_str(), format.c_str(), config.value("kind", "?").c_str(),
              (long long)parameters, st.tensors.size());
  std::printf("config: %s\n", config.dump().c_str());
  if (!meta("autoencoder").empty()) std::printf("autoencoder: %s\n", meta("autoencoder").c_str());
  for (const auto& [key, value] : info.items()) {
    if (key == "clip_list") continue;
    std::printf("%s: %s\n", key.c_str(), value.is_string() ? value.get<std::string>().c_str() : value.dump().c_str());
  }
  if (info.contains("clip_list"))
    for (const auto& [role, list] : info["clip_list"].items()) {
      std::printf("%s clips (%zu):", role.c_str(), list.size());
      for (const auto& c : list) std::printf(" %s", c.get<std::string>().c_str());
      std::printf("\n");
    }
  else
    std::printf("(no clip list: this file was trained before strider recorded one)\n");
}

}  // namespace

std::function<bool()> add_model_commands(CLI::App& app, int argc, char** argv) {
  auto a = std::make_shared<TrainArgs>();
  auto* t = app.add_subcommand("train",
                               "train a motion autoencoder (ConvAE, TransformerAE), FootstepNet or a ControlMapper on a folder of clips");
  std::vector<std::string> trainable = model_kind_names();
  std::string kinds;
  for (const ModelKind& k : model_kinds()) kinds += k.name + " (" + k.label + "), ";
  trainable.insert(trainable.end(), {"footsteps", "mapper"});
  t->add_option("MODEL", a->kind, kinds + "footsteps (FootstepNet) or mapper (ControlMapper for --autoencoder)")
      ->required()
      ->check(CLI::IsMember(trainable));
  t->add_option("--data", a->data,
                "folder of clips (.amc/.bvh/.npz, recursive), or a dataset description (.toml: several folders and their split, "
                "docs/models.md)")
      ->default_val(a->data);
  t->add_option("--out", a->out, "weights file (.safetensors is added); the CSV log goes beside it")->required();
  t->add_option("--checkpoint", a->checkpoint, "checkpoint file (default OUT.ckpt.safetensors)");
  t->add_flag("--resume", a->resume, "continue from the checkpoint");
  t->add_option("--epochs", a->epochs, "maximum epochs")->default_val(a->epochs)->check(kPositive);
  t->add_option("--batch", a->batch, "windows per batch")->default_val(a->batch)->check(kPositive);
  std::string rates;
  for (const ModelKind& k : model_kinds()) rates += (rates.empty() ? "" : ", ") + format_number(k.learning_rate, "%g") + " " + k.name;
  t->add_option("--lr", a->lr, "Adam learning rate (default " + rates + ", 1e-3 footsteps, 1e-4 mapper)")->check(kPositive);
  t->add_option("--patience", a->patience, "early stop after this many epochs without a better validation loss")
      ->default_val(a->patience)
      ->check(kPositive);
  t->add_option("--weight-decay", a->weight_decay, "AdamW decoupled weight decay")->default_val(0.0)->check(kNonNegative);
  t->add_option("--clip", a->clip, "gradient norm clip (0: off)")->default_val(1.0)->check(kNonNegative);
  t->add_option("--seed", a->seed, "seed for init, shuffling, dropout")->default_val(1);
  t->add_flag("--no-mirror", a->no_mirror, "no left/right mirror augmentation");
  t->add_flag("--reversed-walks", a->reversed_walks,
              "footsteps and mapper: also train on every walk played backwards, as backward walking (docs/synthesis.md)");
  t->add_option("--skeleton-for", a->skeleton_for, "SUBJECT=FILE.asf for AMC subjects without their own ASF")->default_str("35=09.asf");
  auto* validation = t->add_option("--validation-subjects", a->validation, "subjects held out for early stopping (a folder's)")->default_str("13 49");
  auto* test = t->add_option("--test-subjects", a->test, "subjects never trained on (strider eval; a folder's)")->default_str("09 35");
  add_model_field_options(*t, *a);
  auto* steps = t->add_option_group("FootstepNet");
  steps->add_option("--hidden", a->hidden, "hidden channels")->default_val(a->hidden)->check(kPositive);
  steps->add_option("--width1", a->width1, "first convolution's width (thesis 5, Holden 65)")->default_val(a->width1)->check(kPositive);
  steps->add_option("--width2", a->width2, "second convolution's width (thesis 3, Holden 45)")->default_val(a->width2)->check(kPositive);
  auto* map = t->add_option_group("ControlMapper");
  map->add_option("--autoencoder", a->autoencoder, "the frozen, pretrained autoencoder (models/tae.safetensors)");
  map->add_option("--context", a->context, "control frames on each side of a latent step")->default_val(a->context)->check(kNonNegative);
  map->add_option("--latent-sigma", a->mapper_sigma, "the mapper's fixed Gaussian low-pass over time (frames; 0: off)")
      ->default_val(a->mapper_sigma)
      ->check(kNonNegative);
  map->add_option("--constraint-loss", a->constraint_loss,
                  "weight of the refinement's costs (the terms of --constraint-weight, docs/synthesis.md) in the loss; 0: off")
      ->default_val(a->constraint_loss)
      ->check(kNonNegative);
  map->add_option("--constraint-weight", a->constraint_weights,
                  "TERM=WEIGHT of one of those costs in the loss (as synth's --constrain-weight; defaults: the refinement's)");
  map->add_flag("--mask-padding", a->mask_padding,
                "no loss on the frames that pad a short clip's window (its last pose repeated); measured and not shipped "
                "(docs/synthesis.md)");
  map->add_option("--run-repeats", a->run_repeats, "train on each run (median forward speed > 2 m/s) this many times; measured and not shipped (docs/synthesis.md)")
      ->default_val(a->run_repeats)
      ->check(CLI::Range(1, 100));
  map->add_option("--l2", a->l2, "weight decay (thesis 1e-4); the learning rate defaults to 1e-4")->default_val(a->l2)->check(kNonNegative);
  auto e = std::make_shared<EvalArgs>();
  auto* ev = app.add_subcommand("eval", "score the autoencoders (Table 4.2) and control → motion on held-out clips: tables, CSV, figures");
  ev->add_option("--data", e->data,
                 "evaluate every clip in this folder, treated as unseen (default: the test "
                 "subjects of ../shared/mocap/cmu)");
  ev->add_option("--models", e->models, "folder of weights (.safetensors)")->default_val(e->models);
  ev->add_option("--weights", e->weights, "weights files to evaluate instead of --models");
  ev->add_option("-o,--out", e->out, "output folder for eval.md, eval.csv and the figures")->default_val(e->out);
  auto* eval_test = ev->add_option("--test-subjects", e->test, "subjects of the test split (of a --cmu folder)")->default_str("09 35");
  ev->add_option("--skeleton-for", e->skeleton_for, "SUBJECT=FILE.asf for AMC subjects without their own ASF")->default_str("35=09.asf");
  ev->add_option("--synthesis", e->synthesis,
                 "control → motion table: auto (when --models has the pipeline files), "
                 "on, off, only")
      ->default_val(e->synthesis)
      ->check(CLI::IsMember({"auto", "on", "off", "only"}));
  ev->add_option("--cmu", e->cmu,
                 "the split's folder or dataset description (.toml): its test subjects are evaluated (without --data) and its "
                 "training subjects form the motion-matching database")
      ->default_val(e->cmu);
  ev->add_option("--extra-latent-sigma", e->latent_sigma, "ablation: more smoothing of the mapped latent (frames)")
      ->default_val(e->latent_sigma)
      ->check(kNonNegative);
  ev->add_option("--hop", e->hop, "frames between decoder windows")->default_val(e->hop)->check(kPositive);
  ev->add_option("--overlap", e->overlap, "blend frames at window edges (0: hard cuts)")->default_val(e->overlap)->check(kNonNegative);
  // A plain flag with its own callback: CLI11's negated "!--flag" form printed "{false}" in --help.
  ev->add_flag_callback(
      "--no-lock-feet", [e] { e->lock_feet = false; }, "leave out the rows with foot locking");
  ev->add_flag("--time-reverse", e->time_reverse,
               "evaluate the walks among the clips played backwards: backward walking from forward walks (docs/synthesis.md)");
  add_constrain_options(ev, e->constrain);
  add_latent_pace_options(ev, e->latent_pace);
  add_gait_phase_option(ev, e->phase_from_control);
  ev->add_option("--figure-clip", e->figure_clip, "clip index the control figure shows (default: the longest)");
  ev->add_option("--figure-window", e->figure_window, "window index the figures show (default: the middle one without padding)");
  auto* model = app.add_subcommand("model", "describe strider weights files");
  model->require_subcommand(1);
  auto info_file = std::make_shared<std::string>();
  auto* minfo = model->add_subcommand(
      "info", "what a weights file is and what it was trained on: kind, config, data, subjects, clip counts and list, command");
  minfo->add_option("FILE", *info_file, "a .safetensors strider wrote (autoencoder, mapper or footsteps)")
      ->required()
      ->check(CLI::ExistingFile);
  std::string command = join_args(argc, argv);
  return [a, t, e, ev, minfo, info_file, command, validation, test, eval_test]() {
    a->split_given = validation->count() + test->count() > 0;
    e->split_given = eval_test->count() > 0;
    if (*t)
      run_train(*a, command);
    else if (*ev)
      run_eval(*e);
    else if (*minfo)
      run_model_info(*info_file);
    else
      return false;
    return true;
  };
}

}  // namespace strider::cli

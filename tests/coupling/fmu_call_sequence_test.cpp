// The piston controller FMU driven through the FMI 2.0 co-simulation calling sequence (FMI 2.0.4,
// section 4.2.4, the state machine and its table of allowed calls) with the project's own importer
// pieces (UnpackedFmu, read_model_description, SharedLibrary, resolve_all) calling the C functions
// directly: every state the standard names (instantiated, initialization mode, step complete,
// terminated, error) is visited; in each, the calls the table allows succeed and a few it forbids
// return fmi2Error; the FMU state is saved in each and restored from each into others, and a run
// continued from a restored state is bit-identical to the run that never saved. The logger test
// checks what reaches the importer's logger with debug logging on, off and filtered by category.
#include "coupling/fmu/fmi2_functions.hpp"
#include "coupling/fmu/fmu_archive.hpp"
#include "coupling/fmu/model_description.hpp"
#include "coupling/version.hpp"

#include <bit>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace coflume::fmu {
namespace {

const std::filesystem::path controller_fmu = std::filesystem::path(COFLUME_BINARY_DIR) / "coflume_piston_controller.fmu";

constexpr fmi2ValueReference eta_measured = 1, paddle_x = 10, depth = 100, height = 105;

struct LogEntry {
  fmi2Status status;
  std::string category, message;
};

void record_log(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status, fmi2String category,
                fmi2String format, ...) {
  char text[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  static_cast<std::vector<LogEntry>*>(environment)->push_back({status, category ? category : "", text});
}

// One loaded FMU binary and one instance of it.
class Fmu {
 public:
  explicit Fmu(bool logging_on = false)
      : unpacked_(controller_fmu),
        model_(read_model_description(unpacked_.directory() / "modelDescription.xml")),
        library_(unpacked_.directory() / "binaries" / "linux64" / (model_.model_identifier + ".so")),
        f(resolve_all(library_)) {
    callbacks_.logger = record_log;
    callbacks_.componentEnvironment = &log;
    c = f.instantiate("sequence", fmi2CoSimulation, model_.guid.c_str(), "", &callbacks_, fmi2_false,
                      logging_on ? fmi2_true : fmi2_false);
    if (c == nullptr) throw std::runtime_error("fmi2Instantiate failed");
  }
  ~Fmu() { f.free_instance(c); }

  double get(fmi2ValueReference vr) {
    double value = NAN;
    EXPECT_EQ(f.get_real(c, &vr, 1, &value), fmi2OK) << "fmi2GetReal(" << vr << ")";
    return value;
  }
  fmi2Status set(fmi2ValueReference vr, double value) { return f.set_real(c, &vr, 1, &value); }
  fmi2FMUstate save() {
    fmi2FMUstate state = nullptr;
    EXPECT_EQ(f.get_fmu_state(c, &state), fmi2OK);
    return state;
  }
  void restore(fmi2FMUstate state) { ASSERT_EQ(f.set_fmu_state(c, state), fmi2OK); }
  void free(fmi2FMUstate& state) { ASSERT_EQ(f.free_fmu_state(c, &state), fmi2OK); }
  void initialise() {
    ASSERT_EQ(f.setup_experiment(c, fmi2_false, 0.0, 0.0, fmi2_false, 0.0), fmi2OK);
    ASSERT_EQ(f.enter_initialization_mode(c), fmi2OK);
    ASSERT_EQ(f.exit_initialization_mode(c), fmi2OK);
  }
  // Steps of 0.01 s from step `first` on, with a synthetic reflected wave at the gauge (so the
  // absorption and the drift loop work); returns the paddle displacement after each step.
  std::vector<double> run(int first, int steps) {
    std::vector<double> x;
    for (int k = first; k < first + steps; ++k) {
      const double t = 0.01 * k;
      EXPECT_EQ(set(eta_measured, 0.02 * std::sin(3.9 * t) + 0.004 * std::cos(1.3 * t)), fmi2OK);
      EXPECT_EQ(f.do_step(c, t, 0.01, fmi2_true), fmi2OK) << "fmi2DoStep at t = " << t;
      x.push_back(get(paddle_x));
    }
    return x;
  }
  bool logged(std::string_view category, std::string_view text) const {
    for (const auto& entry : log) {
      if (entry.category == category && entry.message.find(text) != std::string::npos) return true;
    }
    return false;
  }

  std::vector<LogEntry> log;

 private:
  UnpackedFmu unpacked_;
  ModelDescription model_;
  SharedLibrary library_;
  fmi2CallbackFunctions callbacks_{};

 public:
  Fmi2Functions f;
  fmi2Component c = nullptr;
};

void expect_bit_identical(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i])) << what << " at step " << i;
  }
}

bool terminated(Fmu& fmu) {
  fmi2Boolean value = fmi2_false;
  EXPECT_EQ(fmu.f.get_boolean_status(fmu.c, fmi2Terminated, &value), fmi2OK);
  return value == fmi2_true;
}

TEST(FmuCallSequence, EveryStateAllowsWhatTheStandardAllowsAndStatesRestoreAcrossThem) {
  // The reference: H = 0.03 m (not the start value), 300 + 200 steps without any save.
  Fmu reference;
  ASSERT_EQ(reference.set(height, 0.03), fmi2OK);
  reference.initialise();
  const auto first_part = reference.run(0, 300);
  const auto second_part = reference.run(300, 200);

  Fmu fmu;
  // instantiated: set a parameter, save; reading variables and stepping are not allowed yet.
  ASSERT_EQ(fmu.set(height, 0.03), fmi2OK);
  fmi2FMUstate in_instantiated = fmu.save();
  double value = 0.0;
  const fmi2ValueReference x_ref = paddle_x;
  EXPECT_EQ(fmu.f.get_real(fmu.c, &x_ref, 1, &value), fmi2Error);
  EXPECT_EQ(fmu.f.do_step(fmu.c, 0.0, 0.01, fmi2_true), fmi2Error);
  EXPECT_EQ(fmu.f.set_debug_logging(fmu.c, fmi2_false, 0, nullptr), fmi2OK);

  // initialization mode: inputs and parameters may be set, variables read, the state saved.
  ASSERT_EQ(fmu.f.setup_experiment(fmu.c, fmi2_false, 0.0, 0.0, fmi2_false, 0.0), fmi2OK);
  ASSERT_EQ(fmu.f.enter_initialization_mode(fmu.c), fmi2OK);
  EXPECT_EQ(fmu.get(paddle_x), 0.0);
  EXPECT_EQ(fmu.get(height), 0.03);
  fmi2FMUstate in_initialisation = fmu.save();
  EXPECT_EQ(fmu.f.do_step(fmu.c, 0.0, 0.01, fmi2_true), fmi2Error);
  ASSERT_EQ(fmu.f.exit_initialization_mode(fmu.c), fmi2OK);

  // step complete: run, save, run on; parameters are fixed now.
  expect_bit_identical(fmu.run(0, 300), first_part, "first part");
  EXPECT_EQ(fmu.set(height, 0.05), fmi2Error);
  fmi2FMUstate in_stepping = fmu.save();
  double last_time = 0.0;
  EXPECT_EQ(fmu.f.get_real_status(fmu.c, fmi2LastSuccessfulTime, &last_time), fmi2OK);
  EXPECT_DOUBLE_EQ(last_time, 3.0);
  expect_bit_identical(fmu.run(300, 200), second_part, "second part");

  // terminated: variables still readable, the state can be saved; no steps, no inputs.
  ASSERT_EQ(fmu.f.terminate(fmu.c), fmi2OK);
  EXPECT_TRUE(terminated(fmu));
  EXPECT_EQ(fmu.get(paddle_x), second_part.back());
  fmi2FMUstate in_terminated = fmu.save();
  EXPECT_EQ(fmu.f.do_step(fmu.c, 5.0, 0.01, fmi2_true), fmi2Error);
  EXPECT_EQ(fmu.set(eta_measured, 0.0), fmi2Error);

  // terminated -> the stepping state: the run continues as if never terminated.
  fmu.restore(in_stepping);
  EXPECT_FALSE(terminated(fmu));
  expect_bit_identical(fmu.run(300, 200), second_part, "second part after restoring from terminated");

  // stepping -> the state saved after terminate: terminated again, with its outputs.
  fmu.restore(in_terminated);
  EXPECT_TRUE(terminated(fmu));
  EXPECT_EQ(fmu.get(paddle_x), second_part.back());

  // terminated -> initialization mode: exit initialisation and run the whole reference again.
  fmu.restore(in_initialisation);
  EXPECT_EQ(fmu.get(height), 0.03);
  ASSERT_EQ(fmu.f.exit_initialization_mode(fmu.c), fmi2OK);
  expect_bit_identical(fmu.run(0, 300), first_part, "first part after restoring initialization mode");

  // stepping -> instantiated: the parameter set before saving is back, the life cycle starts over.
  fmu.restore(in_instantiated);
  EXPECT_EQ(fmu.f.get_real(fmu.c, &x_ref, 1, &value), fmi2Error);  // instantiated again
  fmu.initialise();
  EXPECT_EQ(fmu.get(height), 0.03);
  expect_bit_identical(fmu.run(0, 300), first_part, "first part after restoring instantiated");

  // error: a model failure (an impossible depth found at initialisation) enters the error state;
  // reading and saving remain allowed, and restoring a good state leaves it.
  fmu.restore(in_instantiated);
  ASSERT_EQ(fmu.set(depth, -1.0), fmi2OK);
  ASSERT_EQ(fmu.f.setup_experiment(fmu.c, fmi2_false, 0.0, 0.0, fmi2_false, 0.0), fmi2OK);
  EXPECT_EQ(fmu.f.enter_initialization_mode(fmu.c), fmi2Error);
  EXPECT_EQ(fmu.f.do_step(fmu.c, 0.0, 0.01, fmi2_true), fmi2Error);
  fmi2FMUstate in_error = fmu.save();
  EXPECT_NE(in_error, nullptr);
  fmu.restore(in_stepping);
  expect_bit_identical(fmu.run(300, 200), second_part, "second part after leaving the error state");
  fmu.restore(in_error);
  EXPECT_EQ(fmu.f.do_step(fmu.c, 0.0, 0.01, fmi2_true), fmi2Error);  // the error state came back

  // fmi2Reset from the error state: instantiated with the start values (H = 0.05 m again).
  ASSERT_EQ(fmu.f.reset(fmu.c), fmi2OK);
  fmu.initialise();
  EXPECT_EQ(fmu.get(height), 0.05);

  for (auto* state : {&in_instantiated, &in_initialisation, &in_stepping, &in_terminated, &in_error}) {
    fmu.free(*state);
    EXPECT_EQ(*state, nullptr);
  }
}

TEST(FmuCallSequence, AStateSavedBeforeInitialisationSerialisesAndRestoresInAnotherInstance) {
  Fmu reference;
  ASSERT_EQ(reference.set(height, 0.02), fmi2OK);
  reference.initialise();
  const auto expected = reference.run(0, 250);

  Fmu a;
  ASSERT_EQ(a.set(height, 0.02), fmi2OK);
  fmi2FMUstate saved = a.save();
  std::size_t size = 0;
  ASSERT_EQ(a.f.serialized_fmu_state_size(a.c, saved, &size), fmi2OK);
  std::vector<fmi2Byte> bytes(size);
  ASSERT_EQ(a.f.serialize_fmu_state(a.c, saved, bytes.data(), bytes.size()), fmi2OK);
  a.free(saved);

  Fmu b;  // stepping already, with the start parameters
  b.initialise();
  b.run(0, 10);
  fmi2FMUstate copy = nullptr;
  ASSERT_EQ(b.f.deserialize_fmu_state(b.c, bytes.data(), bytes.size(), &copy), fmi2OK);
  b.restore(copy);
  b.free(copy);
  b.initialise();
  expect_bit_identical(b.run(0, 250), expected, "run of the restored instance");
}

TEST(FmuCallSequence, DebugMessagesReachTheLoggerOnlyWhenOnAndForTheCategoriesAsked) {
  Fmu fmu(/*logging_on=*/true);
  fmu.initialise();
  fmu.run(0, 3);
  EXPECT_TRUE(fmu.logged("logEvents", "fmi2ExitInitializationMode: now stepping"));
  EXPECT_TRUE(fmu.logged("logFmiCalls", "fmi2DoStep(t = 0.02 s, h = 0.01 s)"));

  // Only logEvents from here.
  const fmi2String events[] = {"logEvents"};
  ASSERT_EQ(fmu.f.set_debug_logging(fmu.c, fmi2_true, 1, events), fmi2OK);
  fmu.log.clear();
  fmi2FMUstate state = fmu.save();
  fmu.run(3, 2);
  EXPECT_TRUE(fmu.logged("logEvents", "fmi2GetFMUstate: saved in state stepping"));
  EXPECT_FALSE(fmu.logged("logFmiCalls", "fmi2DoStep"));

  // An unknown category is an error naming the known ones; the setting stays as it was.
  const fmi2String unknown[] = {"logEverything"};
  EXPECT_EQ(fmu.f.set_debug_logging(fmu.c, fmi2_true, 1, unknown), fmi2Error);
  EXPECT_TRUE(fmu.logged("logStatusError", "unknown log category 'logEverything'; this FMU has: logEvents, logFmiCalls"));

  // Logging off: no debug messages, but errors still reach the logger.
  ASSERT_EQ(fmu.f.set_debug_logging(fmu.c, fmi2_false, 0, nullptr), fmi2OK);
  fmu.log.clear();
  fmu.restore(state);
  fmu.free(state);
  EXPECT_EQ(fmu.f.do_step(fmu.c, 99.0, 0.01, fmi2_true), fmi2Error);
  ASSERT_EQ(fmu.log.size(), 1u);
  EXPECT_EQ(fmu.log[0].category, "logStatusError");
  EXPECT_NE(fmu.log[0].message.find("do_step from t = 99 s"), std::string::npos) << fmu.log[0].message;
}

TEST(FmuCallSequence, ModelDescriptionDeclaresVersionDefaultExperimentAndLogCategories) {
  const UnpackedFmu unpacked(controller_fmu);
  const auto model = read_model_description(unpacked.directory() / "modelDescription.xml");
  EXPECT_EQ(model.version, std::string(version()));
  ASSERT_TRUE(model.default_experiment.has_value());
  EXPECT_EQ(model.default_experiment->start_time_s, 0.0);
  EXPECT_EQ(model.default_experiment->stop_time_s, 60.0);
  EXPECT_EQ(model.default_experiment->tolerance, 1e-8);  // the controller's CVODE relative tolerance
  EXPECT_EQ(model.default_experiment->step_size_s, 0.01);
  std::vector<std::string> expected;
  for (const auto& category : log_categories) expected.emplace_back(category.name);
  EXPECT_EQ(model.log_categories, expected);
}

}  // namespace
}  // namespace coflume::fmu

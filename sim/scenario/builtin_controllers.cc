// The built-in tracking laws: one registration each. A new law is its file pair in
// controller/ and one add() here.
#include "controller/classic_sliding_mode_controller.h"
#include "controller/improved_sliding_mode_controller.h"
#include "controller/kanayama_controller.h"
#include "sim/scenario/controller_registry.h"

namespace wmr {
namespace {

ParameterValues values(std::initializer_list<std::pair<const char*, double>> entries) {
  ParameterValues v;
  for (const auto& [name, value] : entries) v.set(name, value);
  return v;
}

void add_improved_smc(ControllerRegistry& registry) {
  registry.add(
      {"improved_smc",
       "the paper's improved sliding-mode law (eq. 16-20, signs corrected)",
       {{"c", "-", Bound::kNonNegative, std::nullopt,
         "weight of the virtual feedback c f(k w) y_e"},
        {"k", "s/rad", Bound::kNonNegative, std::nullopt, "slope of the shaping function f(k w)"},
        {"eps1", "m/s", Bound::kNonNegative, std::nullopt, "sigmoid reaching gain of s1"},
        {"eps2", "rad/s", Bound::kNonNegative, std::nullopt, "sigmoid reaching gain of s2"},
        {"h1", "1/s", Bound::kNonNegative, std::nullopt, "proportional reaching gain of s1"},
        {"h2", "1/s", Bound::kNonNegative, std::nullopt, "proportional reaching gain of s2"},
        {"lookahead", "m", Bound::kAny, 0.0, "look-ahead offset a (the paper sets a = 0)"},
        {"denominator_min", "-", Bound::kPositive, 1e-3,
         "floor on |1 + alpha_y (x_e + a)|, counted in guarded_denominator_steps"}},
       // The paper's choice for its circle (section 3.2): every gain 1.
       values({{"c", 1}, {"k", 1}, {"eps1", 1}, {"eps2", 1}, {"h1", 1}, {"h2", 1}}),
       [](const ParameterValues& g, double period) {
         const ImprovedSlidingModeGains gains{
             g.number("c"),  g.number("k"),  g.number("eps1"),      g.number("eps2"),
             g.number("h1"), g.number("h2"), g.number("lookahead"), g.number("denominator_min")};
         return std::make_unique<ImprovedSlidingModeController>(gains, period);
       }});
}

void add_classic_smc(ControllerRegistry& registry) {
  registry.add(
      {"classic_smc",
       "the classic sliding-mode baseline: s1 = x_e, sgn (or sat) reaching law",
       {{"eps1", "m/s", Bound::kNonNegative, std::nullopt, "switching gain of s1"},
        {"eps2", "rad/s", Bound::kNonNegative, std::nullopt, "switching gain of s2"},
        {"h1", "1/s", Bound::kNonNegative, std::nullopt, "proportional reaching gain of s1"},
        {"h2", "1/s", Bound::kNonNegative, std::nullopt, "proportional reaching gain of s2"},
        {"boundary_layer", "-", Bound::kNonNegative, 0.0,
         "width of sat(s / width) replacing sgn(s); 0 is pure sgn"},
        {"lookahead", "m", Bound::kAny, 0.0, "look-ahead offset a"},
        {"denominator_min", "-", Bound::kPositive, 1e-3, "floor on |1 + alpha_y (x_e + a)|"}},
       // Every gain 1 with pure sgn: the baseline as the paper's comparison chatters.
       values({{"eps1", 1}, {"eps2", 1}, {"h1", 1}, {"h2", 1}}),
       [](const ParameterValues& g, double) {
         const ClassicSlidingModeGains gains{g.number("eps1"),
                                             g.number("eps2"),
                                             g.number("h1"),
                                             g.number("h2"),
                                             g.number("boundary_layer"),
                                             g.number("lookahead"),
                                             g.number("denominator_min")};
         return std::make_unique<ClassicSlidingModeController>(gains);
       }});
}

void add_kanayama(ControllerRegistry& registry) {
  registry.add(
      {"kanayama",
       "Kanayama et al. (1990): v = v_r cos e_th + kx e_x, w = w_r + v_r (ky e_y + kth sin e_th)",
       {{"kx", "1/s", Bound::kNonNegative, std::nullopt, "gain on the along-track error"},
        {"ky", "1/m^2", Bound::kNonNegative, std::nullopt, "gain on the lateral error"},
        {"ktheta", "1/m", Bound::kNonNegative, std::nullopt, "gain on the heading error"}},
       // About a reference moving at v_r the lateral error obeys
       // e_y'' + v_r ktheta e_y' + v_r^2 ky e_y = 0: ktheta = 2 sqrt(ky) damps it
       // critically, with natural frequency v_r sqrt(ky).
       values({{"kx", 1}, {"ky", 1}, {"ktheta", 2}}),
       [](const ParameterValues& g, double) {
         return std::make_unique<KanayamaController>(
             KanayamaGains{g.number("kx"), g.number("ky"), g.number("ktheta")});
       }});
}

}  // namespace

ParameterValues default_gains(const ControllerEntry& entry) {
  ParameterValues gains;
  for (const ParameterSchema& p : entry.gains) {
    if (p.default_value) gains.set(p.name, *p.default_value);
  }
  for (const auto& [name, value] : entry.default_gains.entries()) gains.set(name, value);
  return gains;
}

std::vector<ParameterSchema> gains_with_defaults(const ControllerEntry& entry) {
  std::vector<ParameterSchema> gains = entry.gains;
  for (ParameterSchema& p : gains) {
    if (!p.default_value && entry.default_gains.has(p.name)) {
      p.default_value = entry.default_gains.number(p.name);
    }
  }
  return gains;
}

ControllerRegistry& controller_registry() {
  static ControllerRegistry registry = [] {
    ControllerRegistry r;
    add_improved_smc(r);
    add_classic_smc(r);
    add_kanayama(r);
    return r;
  }();
  return registry;
}

}  // namespace wmr

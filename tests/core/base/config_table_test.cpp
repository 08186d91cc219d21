// One table per config section: reading with every problem by key path,
// unknown keys, checks of a struct in hand and the markdown schema, all from
// the one table (expected texts by hand from config.hpp's wording).
#include "ssm/core/base/config_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace ssm::config {
namespace {

enum class Color { kRed, kBlue };
constexpr core::EnumNames<Color, 2> kColors{{{{Color::kRed, "red"}, {Color::kBlue, "blue"}}}};

struct Inner {
  bool on = false;
  double gain = 0.0;
};

struct Demo {
  double speed_m_s = 0.0;
  double rate_hz = 20.0;
  bool verbose = false;
  std::string name = "demo";
  Color color = Color::kRed;
  std::vector<double> caps;
  Inner inner;
  double force_n = 0.0;  // given, or from `region`
  double area_m2 = 0.0;  // kept only through the invariant's rule
};

std::shared_ptr<const Table<Demo>> demo_table() {
  auto inner = std::make_shared<Table<Inner>>();
  inner->flag("on", &Inner::on, "use the inner part").off_switch("on", &Inner::on)
      .number("gain", &Inner::gain, Range::non_negative(), "its gain");
  auto t = std::make_shared<Table<Demo>>();
  t->number("speed_m_s", &Demo::speed_m_s, Range::positive(), "top speed")
      .number_or("rate_hz", &Demo::rate_hz, Range::closed(10.0, 1000.0), "how often")
      .flag_or("verbose", &Demo::verbose, "say more")
      .text_or("name", &Demo::name, "what to call it")
      .choice("color", &Demo::color, kColors, "its color")
      .numbers("caps", &Demo::caps, Range::positive(), "tried from the top")
      .section("inner", &Demo::inner, inner, "the inner part")
      .number("force_n", &Demo::force_n, Range::positive(), "F")
      .custom({"region", "string", "", "", "F of a region",
               [](const Reader& r, Demo& d) {
                 if (r.text("region") == "hand") d.force_n = 140.0;
                 else r.problem("region", "unknown region");
               }})
      .exactly_one_of("force_n", "region")
      .invariant("force_n", [](const Demo& d) -> std::string { return d.force_n < 1000.0 ? "" : "must be < 1000"; })
      .finish([](Demo& d) { std::sort(d.caps.begin(), d.caps.end(), std::greater<>()); });
  return t;
}

std::vector<std::string> problems(const Errors& e) {
  std::vector<std::string> out;
  for (const auto& p : e.problems()) out.push_back(p.key + ": " + p.what);
  return out;
}

std::vector<std::string> read_problems(const std::string& yaml, Demo& d) {
  Errors errors;
  demo_table()->read(Reader(YAML::Load(yaml), "demo", errors), d);
  return problems(errors);
}

TEST(ConfigTable, RangesSayWhatIsWrongInTheReadersWords) {
  EXPECT_EQ(Range::positive().problem(0.0), "must be > 0, got 0.000000");
  EXPECT_EQ(Range::positive().problem(0.5), "");
  EXPECT_EQ(Range::non_negative().problem(-1.0), "must be >= 0, got -1.000000");
  EXPECT_EQ(Range::non_negative().problem(0.0), "");
  EXPECT_EQ(Range::closed(10.0, 1000.0).problem(2.0), "must be in [10.000000, 1000.000000], got 2.000000");
  EXPECT_EQ(Range::any().problem(NAN), "must be finite");
  EXPECT_EQ(Range::closed(0.001, 0.05).doc(), "0.001 .. 0.05");
}

TEST(ConfigTable, TheSchemaIsTheTable) {
  EXPECT_EQ(demo_table()->markdown(),
            "| key | type | required or default | range | meaning |\n"
            "|---|---|---|---|---|\n"
            "| `speed_m_s` | number | required | > 0 | top speed |\n"
            "| `rate_hz` | number | `20` | 10 .. 1000 | how often |\n"
            "| `verbose` | true/false | `false` |  | say more |\n"
            "| `name` | string | `demo` |  | what to call it |\n"
            "| `color` | one of `red`, `blue` | required |  | its color |\n"
            "| `caps` | list of numbers | required | each > 0 | tried from the top |\n"
            "| `inner` | mapping | required |  | the inner part |\n"
            "| `inner.on` | true/false | required |  | use the inner part (`on: false` alone needs no other key) |\n"
            "| `inner.gain` | number | required | >= 0 | its gain |\n"
            "| `force_n` | number | exactly one of `force_n`, `region` | > 0 | F |\n"
            "| `region` | string | exactly one of `force_n`, `region` |  | F of a region |\n");
}

TEST(ConfigTable, ReadsAMappingKeepingDefaultsAndFinishing) {
  Demo d;
  EXPECT_TRUE(read_problems("{speed_m_s: 1.5, color: blue, caps: [0.1, 0.5, 0.25], inner: {on: false}, "
                            "region: hand}",
                            d)
                  .empty());
  EXPECT_DOUBLE_EQ(d.speed_m_s, 1.5);
  EXPECT_DOUBLE_EQ(d.rate_hz, 20.0);
  EXPECT_EQ(d.name, "demo");
  EXPECT_EQ(d.color, Color::kBlue);
  EXPECT_EQ(d.caps, (std::vector<double>{0.5, 0.25, 0.1}));
  EXPECT_DOUBLE_EQ(d.force_n, 140.0);
}

TEST(ConfigTable, EveryProblemIsListedByItsKeyPath) {
  Demo d;
  EXPECT_EQ(read_problems("{speed_m_s: -1, rate_hz: 2, name: '', color: green, caps: [1, -2, x], "
                          "inner: {on: true, gain: -1, typo: 1}, force_n: 5, region: hand, extra: 1}",
                          d),
            (std::vector<std::string>{
                "demo.extra: unknown key",
                "demo.speed_m_s: must be > 0, got -1.000000",
                "demo.rate_hz: must be in [10.000000, 1000.000000], got 2.000000",
                "demo.name: must not be empty",
                "demo.color: must be one of red|blue, got 'green'",
                "demo.caps[2]: must be a finite number",
                "demo.caps[1]: must be > 0, got -2.000000",
                "demo.inner.typo: unknown key",
                "demo.inner.gain: must be >= 0, got -1.000000",
                "demo.force_n: give exactly one of force_n or region",
            }));
  EXPECT_EQ(read_problems("{color: red, caps: [], inner: {on: false, gain: 1}}", d),
            (std::vector<std::string>{"demo.speed_m_s: missing (required number)",
                                      "demo.force_n: give exactly one of force_n or region"}));
  // The off switch: more than the switch needs every key.
  EXPECT_EQ(read_problems("{speed_m_s: 1, color: red, caps: [], inner: {on: false, typo: 1}, force_n: 5}", d),
            (std::vector<std::string>{"demo.inner.typo: unknown key", "demo.inner.gain: missing (required number)"}));
  // The invariant speaks only when every key was fine.
  EXPECT_EQ(read_problems("{speed_m_s: 1, color: red, caps: [], inner: {on: false}, force_n: 5000}", d),
            (std::vector<std::string>{"demo.force_n: must be < 1000"}));
}

TEST(ConfigTable, ACheckOfAStructInHandAppliesTheSameRules) {
  Demo d;
  d.speed_m_s = 1.0;
  d.force_n = 100.0;
  d.inner.gain = -1.0;  // the inner part is off: not checked
  Errors ok;
  demo_table()->check(d, ok);
  EXPECT_TRUE(ok.empty()) << ok.to_string();

  d.speed_m_s = NAN;
  d.name.clear();
  d.caps = {1.0, 0.0};
  d.inner.on = true;
  d.force_n = 0.0;  // neither force_n nor a region: nothing set
  d.color = static_cast<Color>(7);
  Errors e;
  const KeyPath at{nullptr, "demo"};
  demo_table()->check(d, e, &at);
  EXPECT_EQ(problems(e), (std::vector<std::string>{
                             "demo.speed_m_s: must be finite",
                             "demo.name: must not be empty",
                             "demo.color: must be one of red|blue",
                             "demo.caps[1]: must be > 0, got 0.000000",
                             "demo.inner.gain: must be >= 0, got -1.000000",
                             "demo.force_n: give exactly one of force_n or region",
                         }));
}

TEST(ConfigTable, InlineKeysStandInTheParentsMapping) {
  struct Outer {
    Demo demo;
    double extra_s = 1.0;
  };
  auto t = std::make_shared<Table<Outer>>();
  t->inline_keys(&Outer::demo, demo_table()).number_or("extra_s", &Outer::extra_s, Range::positive(), "more");
  EXPECT_TRUE(t->knows("speed_m_s"));
  EXPECT_TRUE(t->knows("extra_s"));
  EXPECT_FALSE(t->knows("inner.gain"));
  Outer o;
  Errors errors;
  t->read(Reader(YAML::Load("{speed_m_s: 2, color: red, caps: [], inner: {on: false}, force_n: 5, extra_s: 3, "
                            "nope: 1}"),
                 "", errors),
          o);
  EXPECT_EQ(problems(errors), (std::vector<std::string>{"nope: unknown key"}));
  EXPECT_DOUBLE_EQ(o.demo.speed_m_s, 2.0);
  EXPECT_DOUBLE_EQ(o.extra_s, 3.0);
  // The schema lists the inline keys in place, without a row of their own.
  const std::string md = t->markdown();
  EXPECT_NE(md.find("\n| `speed_m_s` |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `region` | string | exactly one of `force_n`, `region` |  | F of a region |\n| `extra_s` |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace ssm::config

// Parameter resolution against declared specs, and getter errors.
#include <doctest/doctest.h>

#include "runtime/errors.hpp"
#include "runtime/params.hpp"
#include "runtime/text.hpp"

using namespace ganglion;

namespace {
std::vector<ParamSpec> specs() {
  return {
      {"kp", ParamType::kRealVector, std::nullopt, 0.0, 1e4, "N*m/rad", "gains"},
      {"rate", ParamType::kReal, 100.0, 1.0, 1e4, "Hz", "rate"},
      {"taps", ParamType::kInteger, std::int64_t{4}, 1, 64, "", "filter taps"},
      {"name", ParamType::kString, std::string("x"), -1e300, 1e300, "", "label"},
      {"enabled", ParamType::kBoolean, true, -1e300, 1e300, "", "on"},
  };
}
const std::string kOwner = "component 'arm' (controllers.pd)";
}  // namespace

TEST_CASE("defaults fill what is not given; ints are accepted as reals") {
  Params given;
  given.set("kp", std::vector<double>{1, 2}).set("rate", std::int64_t{250});
  const Params p = resolve_params(specs(), given, kOwner);
  CHECK(p.real("rate") == 250.0);
  CHECK(p.integer("taps") == 4);
  CHECK(p.string("name") == "x");
  CHECK(p.boolean("enabled"));
  CHECK(p.reals("kp", 2) == std::vector<double>{1, 2});
}

TEST_CASE("unknown parameter is an error with a did-you-mean") {
  Params given;
  given.set("kp", std::vector<double>{1}).set("rtae", 3.0);
  CHECK_THROWS_WITH_AS(resolve_params(specs(), given, kOwner),
                       "component 'arm' (controllers.pd): unknown parameter 'rtae' (did you mean "
                       "'rate'?)",
                       ConfigError);
}

TEST_CASE("missing required parameter names its type and unit") {
  CHECK_THROWS_WITH_AS(resolve_params(specs(), Params(), kOwner),
                       "component 'arm' (controllers.pd): required parameter 'kp' (real[], "
                       "N*m/rad) is not set",
                       ConfigError);
}

TEST_CASE("wrong type says what was expected and found") {
  Params given;
  given.set("kp", 3.0);
  CHECK_THROWS_WITH_AS(resolve_params(specs(), given, kOwner),
                       "component 'arm' (controllers.pd): parameter 'kp' must be real[], found "
                       "real 3",
                       ConfigError);
}

TEST_CASE("out of range, for scalars and for each vector element") {
  Params given;
  given.set("kp", std::vector<double>{1, -2});
  CHECK_THROWS_WITH_AS(resolve_params(specs(), given, kOwner),
                       "component 'arm' (controllers.pd): parameter 'kp'[1] must be in [0, 10000] "
                       "N*m/rad, found -2",
                       ConfigError);
  given.set("kp", std::vector<double>{1}).set("rate", 0.5);
  CHECK_THROWS_WITH_AS(resolve_params(specs(), given, kOwner),
                       "component 'arm' (controllers.pd): parameter 'rate' must be in [1, 10000] "
                       "Hz, found 0.5",
                       ConfigError);
}

TEST_CASE("getters check presence, type and size") {
  Params p;
  p.set_owner(kOwner);
  p.set("kp", std::vector<double>{1, 2, 3});
  CHECK_THROWS_WITH_AS(p.real("kd"), "component 'arm' (controllers.pd): parameter 'kd' is not set",
                       ConfigError);
  CHECK_THROWS_WITH_AS(p.reals("kp", 7),
                       "component 'arm' (controllers.pd): parameter 'kp' has 3 entries, expected 7",
                       ConfigError);
  CHECK_THROWS_AS(p.boolean("kp"), ConfigError);
}

TEST_CASE("edit distance and suggestions") {
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("same", "same") == 0);
  CHECK(did_you_mean("conections", {"connections", "components", "threads"}) ==
        " (did you mean 'connections'?)");
  CHECK(did_you_mean("zzzzzz", {"connections"}).empty());
}

TEST_CASE("a choice parameter names one of its choices, or says which it may") {
  Params p;
  p.set_owner("component 'planner' (planners.x)");
  p.set("profile", std::string("trapezoid"));
  CHECK(p.choice("profile", {"quintic", "trapezoid", "jerk_limited"}) == 1);
  p.set("profile", std::string("quintc"));
  CHECK_THROWS_WITH_AS(p.choice("profile", {"quintic", "trapezoid", "jerk_limited"}),
                       "component 'planner' (planners.x): parameter 'profile' must be 'quintic', "
                       "'trapezoid' or 'jerk_limited', found 'quintc'",
                       ConfigError);
  CHECK_THROWS_WITH_AS(p.choice("profile", {"pose", "position"}),
                       "component 'planner' (planners.x): parameter 'profile' must be 'pose' or "
                       "'position', found 'quintc'",
                       ConfigError);
}

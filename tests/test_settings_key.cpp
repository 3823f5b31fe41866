// The reuse key of a sweep's points (identify/tm_set.hpp ConfigSpec::pointInputs) is generated from one declaration
// of the settings (the field tables of whirl/fields.hpp), not listed by hand: before, it was a hand-built text without
// a version, so that e.g. the momentum-inflow option or the number of chain segments did not enter it and point files
// of other numerics were silently reused. Checked here:
//  * each settings struct's field table names every field of the struct: the number of fields of the aggregate,
//    counted independently of the table (the largest brace initialiser list it accepts), equals the table's count, so
//    a field added to a struct but not to its table fails;
//  * changing any field of role Input (every leaf of the nested structs and lists, one at a time) changes the key,
//    and changing a field of role Execution or Provenance (thread counts, names, line numbers) does not;
//  * the numerics version is part of the key.
#include <gtest/gtest.h>

#include "aggregate_fields.hpp"
#include "reference_propeller.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "whirl/fields.hpp"
#include "whirl/identify/tm_set.hpp"

using namespace whirl;
using namespace whirl::identify;
using fields::Role;

namespace {

// ---- the number of fields of an aggregate, without its field table: aggregate_fields.hpp ----
using whirl::test_util::aggregateFields;

template <class T>
std::size_t tableFields() {
    std::size_t n = 0;
    const T x{};
    T::fields(x, [&](const char*, const auto&, Role) { ++n; });
    return n;
}

// ---- every leaf of a settings tree, with the role that decides whether it is in the key ----
Role effective(Role outer, Role inner) { return outer == Role::Input || outer == Role::InputHashed ? inner : outer; }

template <class T, class F>
void forEachLeaf(T& x, const std::string& path, Role role, F&& f) {
    if constexpr (fields::hasFields<T>) {
        T::fields(x, [&](const char* n, auto& m, Role r) { forEachLeaf(m, path + "." + n, effective(role, r), f); });
    } else if constexpr (fields::detail::IsVector<T>::value || fields::detail::IsArray<T>::value) {
        for (std::size_t i = 0; i < x.size(); ++i) forEachLeaf(x[i], path + "[" + std::to_string(i) + "]", role, f);
    } else {
        f(path, x, role);
    }
}

// a value different from x of the same type
template <class T>
void perturb(T& x) {
    if constexpr (std::is_same_v<T, bool>) x = !x;
    else if constexpr (std::is_enum_v<T>) x = static_cast<T>(static_cast<int>(x) == 0 ? 1 : 0);
    else if constexpr (std::is_integral_v<T>) x += 1;
    else if constexpr (std::is_floating_point_v<T>) x += 0.5 + std::abs(x);
    else if constexpr (std::is_same_v<T, std::string>) x += "x";
    else if constexpr (fields::detail::IsOptional<T>::value) x = x ? *x + 1.0 : 1.0;
    else static_assert(sizeof(T) == 0, "perturb: unknown leaf type");
}

ConfigSpec baseSpec() {
    ConfigSpec c;
    c.name = "k1";
    c.model_file = "models/propeller.yaml";
    c.prop = whirl::test::referencePropeller();
    c.trim = "windmill";
    c.v = {100.0};
    return c;
}
}  // namespace

TEST(SettingsKey, EveryFieldOfEverySettingsStructIsInItsTable) {
    EXPECT_EQ(tableFields<sim::SimSettings>(), aggregateFields<sim::SimSettings>());
    EXPECT_EQ(tableFields<PulseSettings>(), aggregateFields<PulseSettings>());
    EXPECT_EQ(tableFields<IdentifySettings>(), aggregateFields<IdentifySettings>());
    EXPECT_EQ(tableFields<ConfigSpec>(), aggregateFields<ConfigSpec>());
    EXPECT_EQ(tableFields<propeller::PropellerDefinition>(), aggregateFields<propeller::PropellerDefinition>());
    EXPECT_EQ(tableFields<propeller::BladeDefinition>(), aggregateFields<propeller::BladeDefinition>());
    EXPECT_EQ(tableFields<propeller::Station>(), aggregateFields<propeller::Station>());
    EXPECT_EQ(tableFields<propeller::AeroDefinition>(), aggregateFields<propeller::AeroDefinition>());
    EXPECT_EQ(tableFields<propeller::HubDefinition>(), aggregateFields<propeller::HubDefinition>());
    EXPECT_EQ(tableFields<propeller::OperatingDefinition>(), aggregateFields<propeller::OperatingDefinition>());
    // the counting itself sees a field that a table lacks
    struct Two {
        double a = 0, b = 0;
    };
    EXPECT_EQ(aggregateFields<Two>(), 2u);
}

TEST(SettingsKey, AnyInputChangesThePointKeyAndNothingElseDoes) {
    const ConfigSpec base = baseSpec();
    const std::string key = base.pointInputs(0), set_key = base.describe();
    std::size_t n_leaves = 0;
    {
        ConfigSpec c = base;
        forEachLeaf(c, "spec", Role::Input, [&](const std::string&, auto&, Role) { ++n_leaves; });
    }
    ASSERT_GT(n_leaves, 500u) << "the reference propeller's stations alone have some 90 leaves each";
    std::size_t inputs = 0, others = 0;
    for (std::size_t k = 0; k < n_leaves; ++k) {
        ConfigSpec c = base;
        std::size_t i = 0;
        std::string path;
        Role role = Role::Input;
        forEachLeaf(c, "spec", Role::Input, [&](const std::string& p, auto& x, Role r) {
            if (i++ != k) return;
            perturb(x);
            path = p;
            role = r;
        });
        if (role == Role::PerPoint) continue;  // below
        const bool in_key = role == Role::Input || role == Role::InputHashed;
        (in_key ? inputs : others) += 1;
        EXPECT_EQ(c.pointInputs(0) != key, in_key) << path << (in_key ? " is an input but does not change the key"
                                                                       : " is no input but changes the key");
        EXPECT_EQ(c.describe() != set_key, in_key) << path;
    }
    EXPECT_GT(inputs, 500u);
    EXPECT_GE(others, 4u);  // threads (2), names and paths, station lines
    // the fields set per point: the point's own speed is in its key, the settings' speed and pitch are not (the
    // identification sets them from the point and its trim)
    ConfigSpec c = base;
    c.v = {60.0, 100.0};  // 100 m/s stays the speed nearest V_D: the one with the linearity check
    EXPECT_NE(c.pointInputs(1).find("point V 100 m/s"), std::string::npos) << c.pointInputs(1);
    EXPECT_NE(c.pointInputs(1), c.pointInputs(0));
    c.set.sim.v = 55.0;
    c.set.sim.pitch_075 = 0.3;
    c.set.linearity = !c.set.linearity;
    EXPECT_EQ(c.pointInputs(1), base.pointInputs(0)) << "a point's key does not depend on the other speeds";
}

TEST(SettingsKey, TheNumericsVersionIsPartOfTheKey) {
    const ConfigSpec c = baseSpec();
    EXPECT_NE(c.pointInputs(0, kNumericsVersion + 1), c.pointInputs(0));
    EXPECT_NE(c.describe(kNumericsVersion + 1), c.describe());
    EXPECT_EQ(c.pointInputs(0, kNumericsVersion), c.pointInputs(0));
    EXPECT_NE(c.pointInputs(0).find(fmt::format("numerics version {}", kNumericsVersion)), std::string::npos);
}

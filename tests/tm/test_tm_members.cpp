// The one table of a TM set's members (whirl/tm/set.hpp TransferMatrixSet::members), from which the TM file's
// writer, reader, checksums, child-process transfer and attribute checks are generated (issue 24: "attribute I/O
// from one field table, not mirrored read and write lists"). Checked here, member by member from the table:
//  * the table names every member of the struct (counted independently of the table: tests/aggregate_fields.hpp);
//  * every member survives a write and a read (the file and the way back from the reading process);
//  * the `checksum` attribute covers exactly the members the table places in it, from their format version on;
//  * every attribute rule of the table is enforced by validateAttributes and the writer (the reader of altered files:
//    test_tm_checksum.cpp);
//  * a text attribute of any member may exceed the 64 KiB of a compact HDF5 attribute (before, only model_text,
//    inputs, model_file and operations could: a long frame, trim_law or load_sign could not be written).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#include "aggregate_fields.hpp"
#include "whirl/error.hpp"
#include "whirl/tm/file.hpp"
#include "whirl/tm/set.hpp"

using namespace whirl;
namespace fs = std::filesystem;

namespace {

std::string tmpPath(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("whirl_tm_members_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return (d / name).string();
}

// A valid set (2 speeds, 3 frequencies) whose every member holds a value of its own, different from its default.
whirl::tm::TransferMatrixSet distinctSet() {
    whirl::tm::TransferMatrixSet t;
    t.resize(2, 3);
    t.V = {20.0, 60.0};
    t.freq = {0.5, 3.0, 12.0};
    for (std::size_t k = 0; k < t.H.size(); ++k) t.H[k] = {0.25 * static_cast<double>(k) - 3.0, 1.0 / (1.0 + static_cast<double>(k))};
    int n = 0;
    whirl::tm::TransferMatrixSet::members(t, [&](const whirl::tm::Member& m, auto& v) {
        using T = std::decay_t<decltype(v)>;
        ++n;
        if (m.store == whirl::tm::Store::Data || m.store == whirl::tm::Store::ReadResult) return;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
            v = {0.125 * n, -0.5 * n};
        } else if constexpr (std::is_same_v<T, std::string>) {
            if (m.rule == whirl::tm::Rule::OneOf) {
                const std::string c = m.choices;
                v = c.substr(c.rfind('|') == std::string::npos ? 0 : c.rfind('|') + 1);  // the last choice
            } else {
                v = fmt::format("{} of member {}", m.name, n);
            }
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            v = {fmt::format("first line of member {}", n), "second line"};
        } else if constexpr (std::is_same_v<T, bool>) {
            v = !v;
        } else if constexpr (std::is_same_v<T, int>) {
            v = 3 + n;
        } else if constexpr (std::is_same_v<T, double>) {
            v = 1.5 + 0.25 * n;
        }
    });
    t.model_hash = "";  // the writer sets it from model_text
    return t;
}

// Each member as a text ({:.17g}: exact), by its name.
std::map<std::string, std::string> texts(const whirl::tm::TransferMatrixSet& t) {
    std::map<std::string, std::string> out;
    whirl::tm::TransferMatrixSet::members(t, [&](const whirl::tm::Member& m, const auto& v) {
        using T = std::decay_t<decltype(v)>;
        std::string s;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
            for (double x : v) s += fmt::format("{:.17g} ", x);
        } else if constexpr (std::is_same_v<T, std::vector<std::complex<double>>>) {
            for (const auto& z : v) s += fmt::format("{:.17g},{:.17g} ", z.real(), z.imag());
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            for (const auto& x : v) s += "[" + x + "]";
        } else if constexpr (std::is_same_v<T, std::string>) {
            s = v;
        } else {
            s = fmt::format("{:.17g}", static_cast<double>(v));
        }
        out[m.name] = s;
    });
    return out;
}

std::size_t tableMembers() {
    std::size_t n = 0;
    const whirl::tm::TransferMatrixSet t;
    whirl::tm::TransferMatrixSet::members(t, [&](const whirl::tm::Member&, const auto&) { ++n; });
    return n;
}

}  // namespace

TEST(TmMembers, TheTableNamesEveryMemberOnce) {
    EXPECT_EQ(tableMembers(), test_util::aggregateFields<whirl::tm::TransferMatrixSet>())
        << "a member of whirl::tm::TransferMatrixSet is missing from TransferMatrixSet::members (whirl/tm/set.hpp)";
    EXPECT_EQ(texts(whirl::tm::TransferMatrixSet()).size(), tableMembers()) << "two members of the table have one name";
}

TEST(TmMembers, EveryMemberSurvivesTheFile) {
    const whirl::tm::TransferMatrixSet a = distinctSet();
    const std::string p = tmpPath("members.h5");
    whirl::tm::writeTmFile(p, a);
    const whirl::tm::TransferMatrixSet b = whirl::tm::readTmFile(p);
    const auto ta = texts(a), tb = texts(b);
    const whirl::tm::TransferMatrixSet defaults;
    const auto td = texts(defaults);
    whirl::tm::TransferMatrixSet::members(a, [&](const whirl::tm::Member& m, const auto&) {
        const std::string name = m.name;
        if (m.store == whirl::tm::Store::ReadResult) return;
        if (name == "model_hash" || name == "whirl_version") {  // set by the writer
            EXPECT_FALSE(tb.at(name).empty()) << name;
            return;
        }
        const bool fixed = m.rule == whirl::tm::Rule::OneOf && std::string(m.choices).find('|') == std::string::npos;  // one value only
        if (!fixed) {
            EXPECT_NE(ta.at(name), td.at(name)) << name << ": the test set holds the default";
        }
        EXPECT_EQ(tb.at(name), ta.at(name)) << name << " changed on the way through the file";
    });
    EXPECT_EQ(b.checksum_scope, "all");
    EXPECT_TRUE(b.trim_checksum_verified);
}

TEST(TmMembers, TheChecksumCoversExactlyTheMembersItsTablePlacesInIt) {
    for (int version : {1, 2}) {
        const whirl::tm::TransferMatrixSet base = distinctSet();
        const std::string sum = whirl::tm::dataChecksum(base, version);
        int index = 0;
        whirl::tm::TransferMatrixSet::members(base, [&](const whirl::tm::Member& m, const auto&) {
            const int target = index++;
            whirl::tm::TransferMatrixSet t = base;
            int at = 0;
            // change member `target` only
            whirl::tm::TransferMatrixSet::members(t, [&](const whirl::tm::Member&, auto& v) {
                using T = std::decay_t<decltype(v)>;
                if (at++ != target) return;
                if constexpr (std::is_same_v<T, std::vector<double>>) v.front() += 1.0;
                else if constexpr (std::is_same_v<T, std::vector<std::complex<double>>>) v.front() += 1.0;
                else if constexpr (std::is_same_v<T, std::vector<std::string>>) v.front() += "x";
                else if constexpr (std::is_same_v<T, std::string>) v += "x";
                else if constexpr (std::is_same_v<T, bool>) v = !v;
                else v += 1;
            });
            const bool covered = m.checksum > 0 && version >= m.checksum_since;
            EXPECT_EQ(whirl::tm::dataChecksum(t, version) != sum, covered) << m.name << " (format " << version << ")";
        });
    }
}

TEST(TmMembers, EveryAttributeRuleIsEnforcedOnWriting) {
    int checked = 0;
    const whirl::tm::TransferMatrixSet defaults;
    whirl::tm::TransferMatrixSet::members(defaults, [&](const whirl::tm::Member& rule, const auto&) {
        if (rule.store != whirl::tm::Store::Attribute || rule.rule == whirl::tm::Rule::Any) return;
        whirl::tm::TransferMatrixSet t = distinctSet();
        whirl::tm::TransferMatrixSet::members(t, [&](const whirl::tm::Member& m, auto& v) {
            using T = std::decay_t<decltype(v)>;
            if (std::string(m.name) != rule.name) return;
            if constexpr (std::is_same_v<T, std::string>) v = rule.rule == whirl::tm::Rule::NotEmpty ? "" : "not-a-choice";
            else if constexpr (std::is_same_v<T, double>) v = rule.rule == whirl::tm::Rule::Positive ? 0.0 : -1.0;
            else if constexpr (std::is_same_v<T, int>) v = -1;
        });
        const std::string needle = fmt::format("attribute {} must", rule.name);
        try {
            t.validateAttributes("set");
            ADD_FAILURE() << rule.name << ": validateAttributes accepted a value against its rule";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
        const std::string p = tmpPath(fmt::format("rule-{}.h5", rule.name));
        EXPECT_THROW(whirl::tm::writeTmFile(p, t), Error) << rule.name;
        EXPECT_FALSE(fs::exists(p)) << rule.name;
        ++checked;
    });
    // frame units dof_order load_order rotation omega_rad_s rho_kg_m3 blade_variant k_scale m_scale n_modes pulse_amplitude
    // pulse_width_s pulse_samples_per_width pulse_record_widths f_max_hz mask
    EXPECT_EQ(checked, 17);
}

TEST(TmMembers, AnyTextAttributeMayBeLongerThanACompactHdf5Attribute) {
    whirl::tm::TransferMatrixSet t = distinctSet();
    t.frame = "P rotated: " + std::string(70000, 'r');
    t.trim_law = std::string(80000, 't');
    const std::string p = tmpPath("long.h5");
    whirl::tm::writeTmFile(p, t);
    const whirl::tm::TransferMatrixSet b = whirl::tm::readTmFile(p);
    EXPECT_EQ(b.frame, t.frame);
    EXPECT_EQ(b.trim_law, t.trim_law);
    EXPECT_EQ(b.model_text, t.model_text);
}

// The schema layer: validation rules, SI conversion, defaults, and the FILE:LINE: key 'x': rule format.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/record.hpp"
#include "whirl/schema_doc.hpp"
#include "whirl/yaml_text.hpp"

using namespace whirl;
using whirl::schema::Record;
using whirl::schema::Schema;

namespace {
const Schema& itemSchema() {
    static const Schema s = [] {
        Schema s("item", "an item");
        s.real("x", "m", "a length").req().positive();
        s.angle("a", "an angle").def(90.0).atLeast(-180).atMost(180);
        return s;
    }();
    return s;
}
const Schema& rootSchema() {
    static const Schema s = [] {
        Schema s("root", "test root");
        s.integer("n", "a count").req().atLeast(1).atMost(10);
        s.real("f", "-", "a fraction").def(0.5).atLeast(0).less(1);
        s.boolean("on", "a switch").def(false);
        s.choice("mode", {"a", "b"}, "a choice").def("a");
        s.reals("v", "m/s", "speeds").nonNegative();
        s.matrix("m", "-", 2, 2, "a matrix");
        s.objects("items", itemSchema(), "items");
        s.object("sub", itemSchema(), "one item");
        return s;
    }();
    return s;
}

// Parse and return the InputError (fails the test when none is thrown).
InputError errorOf(const std::string& text) {
    try {
        Record::parseText(text, "t.yaml", rootSchema());
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return InputError("", 0, "", "");
}
}  // namespace

TEST(Schema, ValuesDefaultsAndSIConversion) {
    const Record r = Record::parseText("n: 3\nv: [1, 2.5]\nitems:\n  - {x: 2}\n  - {x: 1.5, a: 45}\nm: [[1, 2], [3, 4]]\n",
                                       "t.yaml", rootSchema());
    EXPECT_EQ(r.integer("n"), 3);
    EXPECT_DOUBLE_EQ(r.real("f"), 0.5);  // default
    EXPECT_FALSE(r.boolean("on"));
    EXPECT_EQ(r.text("mode"), "a");
    EXPECT_EQ(r.reals("v"), (std::vector<double>{1, 2.5}));
    const auto items = r.objects("items");
    ASSERT_EQ(items.size(), 2u);
    EXPECT_DOUBLE_EQ(items[0].real("a"), kPi / 2);  // default 90 deg -> rad
    EXPECT_DOUBLE_EQ(items[1].real("a"), kPi / 4);
    EXPECT_EQ(items[1].line(), 5);
    EXPECT_EQ(items[1].path("x"), "items[1].x");
    EXPECT_DOUBLE_EQ(r.matrix("m")[1][0], 3.0);
    EXPECT_FALSE(r.has("sub"));
}

TEST(Schema, ErrorsNameFileLineKeyAndRule) {
    struct Case {
        std::string text, key, rule_part;
        int line;
    };
    const std::vector<Case> cases = {
        {"n: 3\nbogus: 1\n", "bogus", "unknown key", 2},
        {"f: 0.2\n", "n", "required key is missing", 1},
        {"n: 0\n", "n", "must be [1, 10]", 1},
        {"n: 2.5\n", "n", "expected an integer", 1},
        {"n: 3\nf: 1\n", "f", "must be [0, 1)", 2},
        {"n: 3\nf: abc\n", "f", "expected a finite number", 2},
        {"n: 3\non: maybe\n", "on", "expected true or false", 2},
        {"n: 3\nmode: c\n", "mode", "must be one of a|b", 2},
        {"n: 3\nv: [1, -2]\n", "v", "must be >= 0", 2},
        {"n: 3\nm: [[1, 2]]\n", "m", "expected a list of 2 rows", 2},
        {"n: 3\nitems:\n  - {x: 1}\n  - {x: -1}\n", "items[1].x", "must be > 0", 4},
        {"n: 3\nitems:\n  - {x: 1}\n  - {y: 1}\n", "items[1].y", "unknown key", 4},
        {"n: 3\nsub: {a: 10}\n", "sub.x", "required key is missing", 2},
        {"n: 3\nn: 4\n", "n", "key given twice", 2},
        // issue 15: a key without a value is not its default; numbers are decimal and whole
        {"n: 3\nf:\n", "f", "the key has no value: give one, or leave the key out for its default (0.5)", 2},
        {"n: 3\nf: ~\n", "f", "the key has no value", 2},
        {"n:\n", "n", "required key has no value", 1},
        {"n: 3\nf: 0x1p-2\n", "f", "expected a finite number", 2},
        {"n: 0x3\n", "n", "expected an integer", 1},
        {"n: 3\nf: .nan\n", "f", "expected a finite number", 2},
        {"n: 3\nf: 0.25abc\n", "f", "expected a finite number", 2},
    };
    for (const auto& c : cases) {
        const InputError e = errorOf(c.text);
        EXPECT_EQ(e.file(), "t.yaml");
        EXPECT_EQ(e.key(), c.key) << c.text;
        EXPECT_EQ(e.line(), c.line) << c.text;
        EXPECT_NE(std::string(e.what()).find(c.rule_part), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("t.yaml:" + std::to_string(c.line) + ": key '" + c.key + "': ", 0), 0u) << e.what();
    }
}

TEST(Schema, MalformedYamlNamesTheLine) {
    const InputError e = errorOf("n: 3\nv: [1, 2\nf: 0.1\n");
    EXPECT_GT(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos);
}

// yaml-cpp 0.7's multi-document reader never returns when a ',' starts a document (found by the fuzz
// targets); Whirl's one YAML reader must answer each of these with an InputError at the right line, and
// report a second document or trailing text as such. Run in a thread so that a regression fails the test
// by its deadline instead of hanging the suite.
TEST(Schema, CommaOutsideFlowAndTrailingTextAreErrorsNotHangs) {
    struct Case {
        std::string text, rule;
        int line;
    };
    const std::vector<Case> cases = {
        {",", "',' outside a flow collection", 1},
        {"\n\n,", "',' outside a flow collection", 3},
        {"# comment\n,a", "',' outside a flow collection", 2},
        {"n: 3\n---\n,", "second YAML document", 2},
        {"[a] ,", "',' outside a flow collection", 1},
        {"\"x\"\n,", "',' outside a flow collection", 2},
        {"- a\n,", "',' outside a flow collection", 2},
        {"n: 3\n---\nn: 4\n", "second YAML document", 2},
        {"n: 3\n...\nn: 4\n", "text after the end of the document", 3},
    };
    for (const Case& c : cases) {
        // a detached thread: a regression that hangs fails here at the deadline (the process ends it at exit)
        auto task = std::make_shared<std::packaged_task<std::pair<int, std::string>()>>([text = c.text] {
            try {
                schema::loadYamlText(text, "t.yaml");
            } catch (const InputError& e) {
                return std::make_pair(e.line(), std::string(e.what()));
            }
            return std::make_pair(-1, std::string("no error"));
        });
        std::future<std::pair<int, std::string>> result = task->get_future();
        std::thread([task] { (*task)(); }).detach();
        ASSERT_EQ(result.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "hangs on: " << c.text;
        const auto [line, what] = result.get();
        EXPECT_EQ(line, c.line) << c.text << " -> " << what;
        EXPECT_NE(what.find(c.rule), std::string::npos) << c.text << " -> " << what;
    }
    EXPECT_TRUE(schema::loadYamlText("n: 3\n...\n", "t.yaml").IsMap());  // an explicit document end is fine
}

TEST(Schema, MarkdownListsEveryKey) {
    const std::string md = schema::toMarkdown({&rootSchema()}, "Test");
    for (const auto* s : {&rootSchema(), &itemSchema()})
        for (const auto& k : s->keys()) EXPECT_NE(md.find("| `" + k.name + "` |"), std::string::npos) << k.name;
    EXPECT_NE(md.find("## `item`"), std::string::npos);
    EXPECT_EQ(md.find("## `item`"), md.rfind("## `item`")) << "each sub-schema once";
}

// Review: `{:g}` wrote a default of 2 pi as 6.28319, and the value read back from that text was the rounded one
// (a propeller file's cl_alpha default 2 pi became 6.28319 in the computation). Defaults keep full precision: the
// value read is the declared double, and the reference shows its shortest round-trip text.
TEST(Schema, DefaultsKeepFullPrecision) {
    static const Schema s = [] {
        Schema s("precise", "defaults");
        s.real("slope", "1/rad", "lift slope").def(2 * kPi).positive();
        s.real("tiny", "-", "a small number").def(1.0 / 3.0 * 1e-9).less(2 * kPi);
        return s;
    }();
    const Record r = Record::parseText("{}\n", "p.yaml", s);
    EXPECT_EQ(r.real("slope"), 2 * kPi);
    EXPECT_EQ(r.real("tiny"), 1.0 / 3.0 * 1e-9);
    const std::string md = schema::toMarkdown({&s}, "P");
    EXPECT_NE(md.find("`6.283185307179586`"), std::string::npos) << md;
    EXPECT_NE(md.find("< 6.283185307179586"), std::string::npos) << md;  // ranges too
    EXPECT_EQ(md.find("6.28319 "), std::string::npos) << md;
    EXPECT_NE(schema::toText({&s}).find("6.283185307179586"), std::string::npos);
}

// Reader of the SOL 145 aerodynamic and flutter cards; layouts and rules in whirl/nastran/aero_cards.hpp.
#include "whirl/nastran/aero_cards.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "bdf_fields.hpp"
#include "coord.hpp"
#include "text.hpp"
#include "whirl/error.hpp"

namespace whirl::nastran {
namespace {

using detail::BulkCard;
using detail::quoted;
using Fields = detail::NamedCardFields;

// ------------------------------------------------------------------------------------ typed field helpers

int intField(const Fields& f, std::size_t i, std::optional<long long> ifBlank, long long min) {
    return static_cast<int>(f.integer(i, ifBlank, min));
}

std::optional<int> optionalInt(const Fields& f, std::size_t i, long long min) {
    if (f.blank(i)) return std::nullopt;
    return intField(f, i, std::nullopt, min);
}

std::optional<double> optionalReal(const Fields& f, std::size_t i) {
    if (f.blank(i)) return std::nullopt;
    return f.real(i);
}

// a real >= min (inclusive) or > min
double realFrom(const Fields& f, std::size_t i, std::optional<double> ifBlank, double min, bool inclusive) {
    const double v = f.real(i, ifBlank);
    if (inclusive ? v < min : v <= min)
        f.fail(i, fmt::format("must be a real number {} {}", inclusive ? ">=" : ">", min), quoted(f.text(i)));
    return v;
}

// a word (upper case) from a list; blank: ifBlank
std::string word(const Fields& f, std::size_t i, const std::string& ifBlank, const std::vector<std::string>& allowed) {
    if (f.blank(i)) {
        if (ifBlank.empty()) f.fail(i, "field is required");
        return ifBlank;
    }
    const std::string w = detail::upper(f.text(i));
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), w) == allowed.end()) {
        std::string list;
        for (const std::string& a : allowed)
            list += (list.empty() ? "" : ", ") + a;
        f.fail(i, "must be one of " + list, quoted(f.text(i)));
    }
    return w;
}

int symmetry(const Fields& f, std::size_t i) {
    return static_cast<int>(f.integer(i, 0, -1, 1));
}

// The ID field of a card (field 2, > 0) with the card then named by it in errors; a duplicate is an error.
template <class Card>
Card& addCard(std::map<int, Card>& m, Fields& f, const BulkCard& card, const std::string& idName) {
    const int id = intField(f, 0, std::nullopt, 1);
    f.setId(id);
    auto it = m.find(id);
    if (it != m.end())
        f.fail(0, fmt::format("{} {} appears twice (first at {}:{})", card.name, idName, it->second.file, it->second.line),
               std::to_string(id));
    Card& c = m[id];
    c.file = card.file;
    c.line = card.line;
    return c;
}

// the values of a list card from field `first` on, blank fields skipped
std::vector<double> realList(const Fields& f, std::size_t first) {
    std::vector<double> v;
    for (std::size_t i = first; i < f.size(); ++i)
        if (!f.blank(i)) v.push_back(f.real(i));
    return v;
}

std::vector<std::string> numbered(const std::string& name, int n) {
    std::vector<std::string> v;
    for (int i = 1; i <= n; ++i)
        v.push_back(name + std::to_string(i));
    return v;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const std::vector<std::string> kAeroFields = {"ACSID", "VELOCITY", "REFC", "RHOREF", "SYMXZ", "SYMXY"};
const std::vector<std::string> kAerosFields = {"ACSID", "RCSID", "REFC", "REFB", "REFS", "SYMXZ", "SYMXY"};
const std::vector<std::string> kCaero1Fields = {"EID", "PID", "CP",  "NSPAN", "NCHORD", "LSPAN", "LCHORD", "IGID",
                                                "X1",  "Y1",  "Z1",  "X12",   "X4",     "Y4",    "Z4",     "X43"};
const std::vector<std::string> kSet2Fields = {"SID", "MACRO", "SP1", "SP2", "CH1", "CH2", "ZMAX", "ZMIN"};
const std::vector<std::string> kSpline1Fields = {"EID", "CAERO", "BOX1", "BOX2", "SETG",
                                                 "DZ",  "METH",  "USAGE", "NELEM", "MELEM"};
const std::vector<std::string> kSpline2Fields = {"EID", "CAERO", "ID1", "ID2",  "SETG", "DZ",
                                                 "DTOR", "CID",  "DTHX", "DTHY", "",     "USAGE"};
const std::vector<std::string> kFlutterFields = {"SID", "METHOD", "DENS", "MACH", "RFREQ/VEL", "IMETH", "NVALUE", "EPS"};
const std::vector<std::string> kEigrFields = {"SID", "METHOD", "F1", "F2", "NE", "ND", "", "", "NORM", "G", "C"};
const std::vector<std::string> kEigrlFields = {"SID", "V1", "V2", "ND", "MSGLVL", "MAXSET", "SHFSCL", "NORM"};
const std::vector<std::string> kParamFields = {"N", "V1", "V2"};
const std::vector<std::string> kFlfactThruFields = {"SID", "F1", "THRU", "FNF", "NF", "FMID"};

const std::set<std::string> kCardsRead = {"AERO",    "AEROS",   "CAERO1",  "PAERO1",  "AEFACT", "SET1",
                                          "SET2",    "SPLINE1", "SPLINE2", "MKAERO1", "MKAERO2", "FLFACT",
                                          "FLUTTER", "EIGR",    "EIGRL",   "PARAM"};

class AeroReader {
public:
    AeroCards run(const std::vector<BulkCard>& cards) {
        out_.bulk = detail::resolveBulkCards(cards);
        for (auto it = out_.bulk.ignoredCards.begin(); it != out_.bulk.ignoredCards.end();)
            it = kCardsRead.count(it->first) ? out_.bulk.ignoredCards.erase(it) : std::next(it);
        out_.ignoredCards = out_.bulk.ignoredCards;
        for (const BulkCard& card : cards)
            read(card);
        // references, once every card is known (bulk data is not ordered)
        if (aeroCard_) checkAcsid(*aeroCard_, out_.aero->acsid);
        if (aerosCard_) checkAcsid(*aerosCard_, out_.aeros->acsid);
        for (const BulkCard& card : cards) {
            if (card.name == "CAERO1") resolveCaero1(card);
        }
        for (const BulkCard& card : cards) {
            if (card.name == "SPLINE1" || card.name == "SPLINE2") checkSpline(card);
            if (card.name == "FLUTTER") checkFlutter(card);
        }
        return std::move(out_);
    }

private:
    AeroCards out_;
    const BulkCard* aeroCard_ = nullptr;
    const BulkCard* aerosCard_ = nullptr;

    void read(const BulkCard& card) {
        const std::string& n = card.name;
        if (n == "AERO") aero(card);
        else if (n == "AEROS") aeros(card);
        else if (n == "CAERO1") caero1(card);
        else if (n == "PAERO1") paero1(card);
        else if (n == "AEFACT") aefact(card);
        else if (n == "SET1") set1(card);
        else if (n == "SET2") set2(card);
        else if (n == "SPLINE1") spline1(card);
        else if (n == "SPLINE2") spline2(card);
        else if (n == "MKAERO1") mkaero1(card);
        else if (n == "MKAERO2") mkaero2(card);
        else if (n == "FLFACT") flfact(card);
        else if (n == "FLUTTER") flutter(card);
        else if (n == "EIGR") eigr(card);
        else if (n == "EIGRL") eigrl(card);
        else if (n == "PARAM") param(card);
    }

    // a second card of a kind that may appear once
    static void once(const BulkCard& card, const BulkCard* first) {
        if (first)
            throw InputError(card.file, card.line, card.name,
                             fmt::format("only one {} entry may appear in the bulk data (first at {}:{})", card.name,
                                         first->file, first->line));
    }

    void aero(const BulkCard& card) {
        once(card, aeroCard_);
        aeroCard_ = &card;
        Fields f(card, kAeroFields);
        f.rejectExtraFields();
        AeroCard a;
        a.acsid = intField(f, 0, 0, 0);
        a.velocity = optionalReal(f, 1);
        a.refc = realFrom(f, 2, std::nullopt, 0.0, false);
        a.rhoref = realFrom(f, 3, std::nullopt, 0.0, false);
        a.symxz = symmetry(f, 4);
        a.symxy = symmetry(f, 5);
        a.file = card.file;
        a.line = card.line;
        out_.aero = a;
    }

    void aeros(const BulkCard& card) {
        once(card, aerosCard_);
        aerosCard_ = &card;
        Fields f(card, kAerosFields);
        f.rejectExtraFields();
        AerosCard a;
        a.acsid = intField(f, 0, 0, 0);
        a.rcsid = intField(f, 1, 0, 0);
        a.refc = realFrom(f, 2, std::nullopt, 0.0, false);
        a.refb = realFrom(f, 3, std::nullopt, 0.0, false);
        a.refs = realFrom(f, 4, std::nullopt, 0.0, false);
        a.symxz = symmetry(f, 5);
        a.symxy = symmetry(f, 6);
        a.file = card.file;
        a.line = card.line;
        out_.aeros = a;
    }

    // the system of field i of card, 0 = basic; InputError when the deck does not define it
    const CoordSystem& system(const Fields& f, std::size_t i, int id) const {
        static const CoordSystem basic;
        if (id == 0) return basic;
        auto it = out_.bulk.coords.find(id);
        if (it == out_.bulk.coords.end()) f.fail(i, "coordinate system is not defined in the deck", std::to_string(id));
        return it->second;
    }

    void checkAcsid(const BulkCard& card, int acsid) const {
        Fields f(card, card.name == "AERO" ? kAeroFields : kAerosFields);
        const CoordSystem& cs = system(f, 0, acsid);
        if (cs.type != CoordType::Rectangular)
            f.fail(0, "the aerodynamic coordinate system must be rectangular", fmt::format("{} {}", cs.card, acsid));
    }

    void caero1(const BulkCard& card) {
        Fields f(card, kCaero1Fields);
        Caero1Card& c = addCard(out_.caero1, f, card, "EID");
        c.eid = intField(f, 0, std::nullopt, 1);
        c.pid = intField(f, 1, std::nullopt, 1);
        c.cp = intField(f, 2, 0, 0);
        c.nspan = intField(f, 3, 0, 0);
        c.nchord = intField(f, 4, 0, 0);
        c.lspan = intField(f, 5, 0, 0);
        c.lchord = intField(f, 6, 0, 0);
        if (c.nspan == 0 && c.lspan == 0) f.fail(3, "NSPAN or LSPAN must be given (boxes along the span)");
        if (c.nchord == 0 && c.lchord == 0) f.fail(4, "NCHORD or LCHORD must be given (boxes along the chord)");
        if (c.nspan > 0 && c.lspan > 0) f.fail(5, "give NSPAN or LSPAN, not both", quoted(f.text(5)));
        if (c.nchord > 0 && c.lchord > 0) f.fail(6, "give NCHORD or LCHORD, not both", quoted(f.text(6)));
        c.igid = intField(f, 7, std::nullopt, 1);
        if (f.size() < kCaero1Fields.size() && f.blank(8))
            f.fail(f.size(), "CAERO1 needs its continuation with points 1 and 4 and the chords X12, X43 (the card "
                             "ends before this field)");
        c.x1_cp = {f.real(8, 0.0), f.real(9, 0.0), f.real(10, 0.0)};
        c.x12 = realFrom(f, 11, 0.0, 0.0, true);
        c.x4_cp = {f.real(12, 0.0), f.real(13, 0.0), f.real(14, 0.0)};
        c.x43 = realFrom(f, 15, 0.0, 0.0, true);
        if (c.x12 == 0.0 && c.x43 == 0.0) f.fail(15, "the chords X12 and X43 are both zero (no panel)");
    }

    // divisions of a CAERO1 side: n equal boxes, or the AEFACT values (fractions 0..1, increasing)
    std::vector<double> divisions(const Fields& f, int n, std::size_t lField, int l) const {
        std::vector<double> d;
        if (n > 0) {
            for (int i = 0; i <= n; ++i)
                d.push_back(static_cast<double>(i) / n);
            return d;
        }
        auto it = out_.aefact.find(l);
        if (it == out_.aefact.end()) f.fail(lField, "AEFACT is not defined in the deck", std::to_string(l));
        const AefactCard& a = it->second;
        d = a.values;
        const std::string at = fmt::format(" (AEFACT {} at {}:{})", l, a.file, a.line);
        if (d.size() < 2) f.fail(lField, "the AEFACT of box divisions needs at least 2 values" + at);
        for (std::size_t i = 0; i < d.size(); ++i) {
            if (d[i] < 0.0 || d[i] > 1.0)
                f.fail(lField, "box divisions are fractions of the side: each AEFACT value must lie in [0, 1]" + at,
                       fmt::format("{}", d[i]));
            if (i > 0 && d[i] <= d[i - 1])
                f.fail(lField, "box divisions must increase" + at, fmt::format("{} after {}", d[i], d[i - 1]));
        }
        return d;
    }

    void resolveCaero1(const BulkCard& card) {
        Fields f(card, kCaero1Fields);
        Caero1Card& c = out_.caero1.at(intField(f, 0, std::nullopt, 1));
        f.setId(c.eid);
        if (!out_.paero1.count(c.pid)) f.fail(1, "PAERO1 is not defined in the deck", std::to_string(c.pid));
        const CoordSystem& cp = system(f, 2, c.cp);
        const int acsid = out_.aero ? out_.aero->acsid : out_.aeros ? out_.aeros->acsid : 0;
        static const CoordSystem basic;
        const CoordSystem& ac = acsid == 0 ? basic : out_.bulk.coords.at(acsid);  // checked in checkAcsid
        const Eigen::Vector3d xAero = ac.R_basic_local.col(0);
        c.x1_basic = cp.origin_basic + cp.R_basic_local * detail::toCartesian(cp.type, c.x1_cp);
        c.x4_basic = cp.origin_basic + cp.R_basic_local * detail::toCartesian(cp.type, c.x4_cp);
        c.x2_basic = c.x1_basic + c.x12 * xAero;
        c.x3_basic = c.x4_basic + c.x43 * xAero;
        if ((c.x4_basic - c.x1_basic).norm() == 0.0) f.fail(12, "points 1 and 4 coincide (no span)");
        c.spanDivisions = divisions(f, c.nspan, 5, c.lspan);
        c.chordDivisions = divisions(f, c.nchord, 6, c.lchord);
    }

    void paero1(const BulkCard& card) {
        Fields f(card, concat({"PID"}, numbered("B", 6)));
        Paero1Card& p = addCard(out_.paero1, f, card, "PID");
        p.pid = intField(f, 0, std::nullopt, 1);
        for (std::size_t i = 1; i <= 6; ++i)
            if (!f.blank(i)) p.bodies.push_back(intField(f, i, std::nullopt, 1));
    }

    void aefact(const BulkCard& card) {
        Fields f(card, {"SID"}, "D");
        AefactCard& a = addCard(out_.aefact, f, card, "SID");
        a.sid = intField(f, 0, std::nullopt, 1);
        a.values = realList(f, 1);
        if (a.values.empty()) f.fail(1, "AEFACT needs at least one value");
    }

    void set1(const BulkCard& card) {
        Fields f(card, {"SID"}, "G");
        Set1Card& s = addCard(out_.set1, f, card, "SID");
        s.sid = intField(f, 0, std::nullopt, 1);
        std::optional<std::size_t> thru;  // field of a THRU waiting for its end
        for (std::size_t i = 1; i < f.size(); ++i) {
            if (f.blank(i)) continue;
            if (detail::upper(f.text(i)) == "THRU") {
                if (s.ids.empty() || thru) f.fail(i, "THRU must follow a grid ID (G1 THRU G2)");
                thru = i;
                continue;
            }
            const int id = intField(f, i, std::nullopt, 1);
            if (thru) {
                const int from = s.ids.back();
                if (id <= from)
                    f.fail(i, fmt::format("the ID after THRU must be greater than the one before it ({})", from),
                           quoted(f.text(i)));
                for (int g = from + 1; g <= id; ++g)
                    s.ids.push_back(g);
                thru.reset();
            } else {
                s.ids.push_back(id);
            }
        }
        if (thru) f.fail(*thru, "THRU needs a grid ID after it (G1 THRU G2)");
        if (s.ids.empty()) f.fail(1, "SET1 needs at least one grid ID");
    }

    void set2(const BulkCard& card) {
        Fields f(card, kSet2Fields);
        Set2Card& s = addCard(out_.set2, f, card, "SID");
        s.sid = intField(f, 0, std::nullopt, 1);
        s.macro = intField(f, 1, std::nullopt, 1);
        s.sp1 = f.real(2);
        s.sp2 = f.real(3);
        s.ch1 = f.real(4);
        s.ch2 = f.real(5);
        s.zmax = f.real(6, 0.0);
        s.zmin = f.real(7, 0.0);
    }

    void spline1(const BulkCard& card) {
        Fields f(card, kSpline1Fields);
        Spline1Card& s = addCard(out_.spline1, f, card, "EID");
        s.eid = intField(f, 0, std::nullopt, 1);
        s.caero = intField(f, 1, std::nullopt, 1);
        s.box1 = intField(f, 2, std::nullopt, 1);
        s.box2 = intField(f, 3, std::nullopt, 1);
        if (s.box2 < s.box1) f.fail(3, fmt::format("BOX2 must not be less than BOX1 ({})", s.box1), quoted(f.text(3)));
        s.setg = intField(f, 4, std::nullopt, 1);
        s.dz = realFrom(f, 5, 0.0, 0.0, true);
        s.method = word(f, 6, "IPS", {"IPS", "TPS", "FPS"});
        s.usage = word(f, 7, "BOTH", {"FORCE", "DISP", "BOTH"});
        s.nelem = intField(f, 8, 10, 1);
        s.melem = intField(f, 9, 10, 1);
    }

    void spline2(const BulkCard& card) {
        Fields f(card, kSpline2Fields);
        Spline2Card& s = addCard(out_.spline2, f, card, "EID");
        s.eid = intField(f, 0, std::nullopt, 1);
        s.caero = intField(f, 1, std::nullopt, 1);
        s.id1 = intField(f, 2, std::nullopt, 1);
        s.id2 = intField(f, 3, std::nullopt, 1);
        if (s.id2 < s.id1) f.fail(3, fmt::format("ID2 must not be less than ID1 ({})", s.id1), quoted(f.text(3)));
        s.setg = intField(f, 4, std::nullopt, 1);
        s.dz = realFrom(f, 5, 0.0, 0.0, true);
        s.dtor = realFrom(f, 6, 1.0, 0.0, false);
        s.cid = intField(f, 7, 0, 0);
        s.dthx = optionalReal(f, 8);
        s.dthy = optionalReal(f, 9);
        if (!f.blank(10)) f.fail(10, "must be blank", quoted(f.text(10)));
        s.usage = word(f, 11, "BOTH", {"FORCE", "DISP", "BOTH"});
    }

    // SPLINE1/2: CAERO exists, the boxes are its boxes, SETG is a SET1 or SET2, SPLINE2's CID is rectangular
    void checkSpline(const BulkCard& card) const {
        const bool two = card.name == "SPLINE2";
        Fields f(card, two ? kSpline2Fields : kSpline1Fields);
        const int eid = intField(f, 0, std::nullopt, 1);
        f.setId(eid);
        int caero = 0, b1 = 0, b2 = 0, setg = 0;
        if (two) {
            const Spline2Card& s = out_.spline2.at(eid);
            caero = s.caero, b1 = s.id1, b2 = s.id2, setg = s.setg;
            const CoordSystem& cs = system(f, 7, s.cid);
            if (cs.type != CoordType::Rectangular)
                f.fail(7, "the spline axis system must be rectangular", fmt::format("{} {}", cs.card, s.cid));
        } else {
            const Spline1Card& s = out_.spline1.at(eid);
            caero = s.caero, b1 = s.box1, b2 = s.box2, setg = s.setg;
        }
        auto it = out_.caero1.find(caero);
        if (it == out_.caero1.end()) f.fail(1, "CAERO1 is not defined in the deck", std::to_string(caero));
        const Caero1Card& c = it->second;
        const std::string boxes =
            fmt::format("CAERO1 {} has boxes {} to {} ({}:{})", c.eid, c.eid, c.lastBox(), c.file, c.line);
        if (b1 < c.eid || b1 > c.lastBox()) f.fail(2, "the first box is not a box of the panel: " + boxes, std::to_string(b1));
        if (b2 > c.lastBox()) f.fail(3, "the last box is not a box of the panel: " + boxes, std::to_string(b2));
        if (!out_.set1.count(setg) && !out_.set2.count(setg))
            f.fail(4, "SET1 or SET2 is not defined in the deck", std::to_string(setg));
    }

    void mkaero1(const BulkCard& card) {
        Fields f(card, concat(numbered("M", 8), numbered("K", 8)));
        f.rejectExtraFields();
        Mkaero1Card m;
        m.file = card.file;
        m.line = card.line;
        for (std::size_t i = 0; i < 8; ++i)
            if (!f.blank(i)) m.machs.push_back(realFrom(f, i, std::nullopt, 0.0, true));
        for (std::size_t i = 8; i < 16; ++i)
            if (!f.blank(i)) m.kfreqs.push_back(realFrom(f, i, std::nullopt, 0.0, false));
        if (m.machs.empty()) f.fail(0, "MKAERO1 needs at least one Mach number");
        if (m.kfreqs.empty())
            f.fail(std::max<std::size_t>(8, f.size()),
                   "MKAERO1 needs its continuation with at least one reduced frequency");
        out_.mkaero1.push_back(std::move(m));
    }

    void mkaero2(const BulkCard& card) {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < std::max<std::size_t>(f8(card), 8) / 2; ++i) {  // M1 K1 M2 K2 ...
            names.push_back(fmt::format("M{}", i + 1));
            names.push_back(fmt::format("K{}", i + 1));
        }
        Fields f(card, names);
        Mkaero2Card m;
        m.file = card.file;
        m.line = card.line;
        for (std::size_t i = 0; i < f.size(); i += 2) {
            if (f.blank(i) && f.blank(i + 1)) continue;
            const double mach = realFrom(f, i, std::nullopt, 0.0, true);
            const double k = realFrom(f, i + 1, std::nullopt, 0.0, false);
            m.machK.emplace_back(mach, k);
        }
        if (m.machK.empty()) f.fail(0, "MKAERO2 needs at least one Mach number and reduced frequency");
        out_.mkaero2.push_back(std::move(m));
    }

    // fields of a card rounded up to whole lines
    static std::size_t f8(const BulkCard& card) { return (card.fields.size() + 7) / 8 * 8; }

    void flfact(const BulkCard& card) {
        const bool thru = detail::upper(card.fields.size() > 2 ? card.fields[2].text : std::string()) == "THRU";
        Fields f = thru ? Fields(card, kFlfactThruFields) : Fields(card, {"SID"}, "F");
        FlfactCard& c = addCard(out_.flfact, f, card, "SID");
        c.sid = intField(f, 0, std::nullopt, 1);
        c.thru = thru;
        if (!thru) {
            c.values = realList(f, 1);
            if (c.values.empty()) f.fail(1, "FLFACT needs at least one value");
            return;
        }
        const double f1 = f.real(1), fnf = f.real(3);
        const int nf = intField(f, 4, std::nullopt, 2);
        const double fmid = f.real(5, (f1 + fnf) / 2.0);
        if (fnf == f1) f.fail(3, "FNF must differ from F1 (F1 THRU FNF NF)", quoted(f.text(3)));
        if (!(std::min(f1, fnf) < fmid && fmid < std::max(f1, fnf)))
            f.fail(5, fmt::format("FMID must lie between F1 ({}) and FNF ({})", f1, fnf), quoted(f.text(5)));
        for (int i = 1; i <= nf; ++i) {
            const double a = (fnf - fmid) * (nf - i), b = (fmid - f1) * (i - 1);
            c.values.push_back((f1 * a + fnf * b) / (a + b));
        }
    }

    void flutter(const BulkCard& card) {
        Fields f(card, kFlutterFields);
        FlutterCard& c = addCard(out_.flutter, f, card, "SID");
        c.sid = intField(f, 0, std::nullopt, 1);
        const std::string m = detail::upper(f.text(1));
        if (m == "PKS" || m == "PKNLS")
            f.fail(1, "the sweep methods PKS and PKNLS are not read (K, KE, PK or PKNL)", quoted(f.text(1)));
        const std::string w = word(f, 1, "", {"K", "KE", "PK", "PKNL"});
        c.method = w == "K" ? FlutterMethod::K : w == "KE" ? FlutterMethod::KE : w == "PK" ? FlutterMethod::PK
                                                                                            : FlutterMethod::PKNL;
        c.dens = intField(f, 2, std::nullopt, 1);
        c.mach = intField(f, 3, std::nullopt, 1);
        c.rfreq = intField(f, 4, std::nullopt, 1);
        c.imeth = word(f, 5, "L", {"L", "S", "TCUB"});
        c.nvalue = optionalInt(f, 6, 1);
        c.eps = realFrom(f, 7, 1.0e-3, 0.0, false);
    }

    void checkFlutter(const BulkCard& card) const {
        Fields f(card, kFlutterFields);
        const FlutterCard& c = out_.flutter.at(intField(f, 0, std::nullopt, 1));
        f.setId(c.sid);
        const int ids[3] = {c.dens, c.mach, c.rfreq};
        for (std::size_t k = 0; k < 3; ++k)
            if (!out_.flfact.count(ids[k])) f.fail(2 + k, "FLFACT is not defined in the deck", std::to_string(ids[k]));
    }

    void eigr(const BulkCard& card) {
        Fields f(card, kEigrFields);
        EigrCard& c = addCard(out_.eigr, f, card, "SID");
        c.sid = intField(f, 0, std::nullopt, 1);
        c.method = word(f, 1, "", {});
        c.f1 = optionalReal(f, 2);
        c.f2 = optionalReal(f, 3);
        c.ne = optionalInt(f, 4, 0);
        c.nd = optionalInt(f, 5, 0);
        for (std::size_t i : {6, 7})
            if (!f.blank(i)) f.fail(i, "must be blank", quoted(f.text(i)));
        c.norm = word(f, 8, "MASS", {"MASS", "MAX", "POINT"});
    }

    void eigrl(const BulkCard& card) {
        Fields f(card, kEigrlFields, "option");  // continuations: option=value entries, not read
        EigrlCard& c = addCard(out_.eigrl, f, card, "SID");
        c.sid = intField(f, 0, std::nullopt, 1);
        c.v1 = optionalReal(f, 1);
        c.v2 = optionalReal(f, 2);
        c.nd = optionalInt(f, 3, 1);
        if (!c.v1 && !c.v2 && !c.nd) f.fail(3, "EIGRL needs V1, V2 or ND");
        c.norm = word(f, 7, "MASS", {"MASS", "MAX"});
    }

    void param(const BulkCard& card) {
        Fields f(card, kParamFields);
        const std::string name = detail::upper(f.text(0));
        if (name.empty()) f.fail(0, "PARAM needs a name");
        f.setLabel(name);
        if (f.blank(1)) f.fail(1, "PARAM needs a value");
        const bool typed = name == "WTMASS" || name == "LMODES" || name == "VREF";
        auto it = out_.params.find(name);
        if (it != out_.params.end()) {
            if (typed) f.fail(0, "PARAM appears twice", name);
            return;  // the first of a PARAM Whirl does not use is kept
        }
        out_.params[name] = f.text(1);
        if (name == "WTMASS") out_.wtmass = realFrom(f, 1, std::nullopt, 0.0, false);
        if (name == "LMODES") out_.lmodes = intField(f, 1, std::nullopt, 0);
        if (name == "VREF") out_.vref = realFrom(f, 1, std::nullopt, 0.0, false);
    }
};

}  // namespace

const char* toString(FlutterMethod m) {
    switch (m) {
        case FlutterMethod::K: return "K";
        case FlutterMethod::KE: return "KE";
        case FlutterMethod::PK: return "PK";
        case FlutterMethod::PKNL: return "PKNL";
    }
    return "?";
}

AeroCards parseAeroCards(const std::string& text, const std::string& file) {
    return AeroReader().run(detail::splitBulkCards(text, file));
}

AeroCards readAeroCards(const std::string& path) {
    return parseAeroCards(detail::readTextFile(path), path);
}

}  // namespace whirl::nastran

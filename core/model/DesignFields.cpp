#include "model/DesignFields.hpp"
#include "numerics/Format.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace isolab {
namespace {

// Numbers in messages: 10 significant digits, as Model's own messages.
std::string fmt(double v) { return formatNumber(v); }

// The JSON strings of each enum, in enum order (the one place they are spelled).
constexpr const char* kCoordinates[] = {"translation", "rotation"};
constexpr const char* kOrientations[] = {"vertical", "horizontal"};
constexpr const char* kExcitationKinds[] = {"base", "force"};
constexpr const char* kRecenterModes[] = {"none", "continuous", "ratchet"};

bool isRotation(const Design& d) { return d.payload.coordinate == Coordinate::Rotation; }
bool isRatchet(const Design& d) { return d.recenter.mode == RecenterMode::Ratchet; }
bool isForce(const Design& d) { return d.excitation.kind == ExcitationKind::Force; }
bool isBase(const Design& d) { return d.excitation.kind == ExcitationKind::Base; }
bool hasRandom(const Design& d) { return d.excitation.random.has_value(); }
// Version-2 keys are written only when used: older programs keep reading such files.
bool forceKeys(const Design& d) { return !isBase(d) || d.excitation.force != 0; }

RandomExcitation& random(Design& d) {
    if (!d.excitation.random)
        d.excitation.random = RandomExcitation{};
    return *d.excitation.random;
}

std::string rangeOrder(const Design& d) {
    if (d.range[0] < d.range[1])
        return {};
    return "must be [min, max] with min < max, got [" + fmt(d.range[0]) + ", " + fmt(d.range[1]) +
           "]";
}
std::string insideRange(const Design& d) {
    // Only meaningful with an ordered range (range[1] reports a reversed one).
    if (!(d.range[0] < d.range[1]) ||
        (d.operatingPoint >= d.range[0] && d.operatingPoint <= d.range[1]))
        return {};
    return "must lie inside range [" + fmt(d.range[0]) + ", " + fmt(d.range[1]) + "], got " +
           fmt(d.operatingPoint);
}
std::string aboveFMin(const Design& d) {
    if (d.excitation.fMax > d.excitation.fMin)
        return {};
    return "must be above f_min (" + fmt(d.excitation.fMin) + "), got " + fmt(d.excitation.fMax);
}
std::string pointCount(const Design& d) {
    const int n = d.excitation.points;
    if (n >= 2 && n <= 100000)
        return {};
    return "must be between 2 and 100000, got " + std::to_string(n);
}
std::string harmonicCount(const Design& d) {
    const int h = d.excitation.harmonics;
    if (h >= 1 && h <= kMaxHarmonics)
        return {};
    return "must be between 1 and " + std::to_string(kMaxHarmonics) + ", got " + std::to_string(h);
}
std::string atMostAnHour(const Design& d) {
    // The time-domain run holds the whole series in memory (a few doubles per sample).
    const double t = d.excitation.random ? d.excitation.random->duration : 0;
    if (t <= 3600)
        return {};
    return "at most one hour (3600 s), got " + fmt(t);
}

// Designated initializers make each row read as a table; the members a row leaves out keep
// their defaults on purpose (GCC 12 would warn about every omitted member).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
const DesignField kFields[] = {
    {.path = "title", .label = "Title", .kind = FieldKind::Text, .panel = FieldPanel::Design,
     .text = [](Design& d) { return &d.title; }},
    {.path = "description", .label = "Description", .kind = FieldKind::Text,
     .panel = FieldPanel::Design,
     .written = [](const Design& d) { return !d.description.empty(); },
     .text = [](Design& d) { return &d.description; }},
    {.path = fieldpath::kPayloadMass, .label = "Payload mass", .panelLabel = "Mass",
     .tooltip = "Isolated mass", .quantity = Quantity::Mass, .bound = Bound::Positive,
     .panel = FieldPanel::Payload, .logScale = true, .sweep = true,
     .required = [](const Design&) { return "missing parameter (Mass, kg)"; },
     .get = [](const Design& d) { return d.payload.mass; },
     .set = [](Design& d, double v) { d.payload.mass = v; }},
    {.path = "payload.coordinate", .label = "Coordinate", .kind = FieldKind::Choice,
     .panel = FieldPanel::Payload, .choices = kCoordinates,
     .get = [](const Design& d) { return double(d.payload.coordinate); },
     .set = [](Design& d, double v) { d.payload.coordinate = Coordinate(int(v)); }},
    {.path = "payload.orientation", .label = "Orientation", .kind = FieldKind::Choice,
     .panel = FieldPanel::Payload, .choices = kOrientations,
     .get = [](const Design& d) { return double(d.payload.orientation); },
     .set = [](Design& d, double v) { d.payload.orientation = Orientation(int(v)); }},
    {.path = "payload.arm", .label = "Payload arm", .panelLabel = "Arm",
     .tooltip = "Distance of the payload from the hinge", .quantity = Quantity::Length,
     .bound = Bound::Positive, .boundNote = " for a rotation coordinate",
     .panel = FieldPanel::Payload, .sweep = true, .applies = isRotation,
     .written = [](const Design& d) { return isRotation(d) || d.payload.arm != Payload{}.arm; },
     .required = [](const Design& d) {
         return isRotation(d) ? "missing: a rotation coordinate needs the payload arm (m)"
                              : nullptr;
     },
     .get = [](const Design& d) { return d.payload.arm; },
     .set = [](Design& d, double v) { d.payload.arm = v; }},
    {.path = "gravity", .label = "Gravity", .tooltip = "Gravitational acceleration",
     .unit = "m/s²", .bound = Bound::NonNegative, .panel = FieldPanel::Payload, .sweep = true,
     .get = [](const Design& d) { return d.gravity; },
     .set = [](Design& d, double v) { d.gravity = v; }},
    {.path = "damping.viscous", .label = "Viscous damping",
     .tooltip = "Viscous damping coefficient c", .unit = "N·s/m", .unitRotation = "N·m·s/rad",
     .bound = Bound::NonNegative, .panel = FieldPanel::Payload, .sweep = true,
     .get = [](const Design& d) { return d.viscousDamping; },
     .set = [](Design& d, double v) { d.viscousDamping = v; }},
    {.path = "added_recenter.mode", .label = "Re-centring", .kind = FieldKind::Choice,
     .choices = kRecenterModes,
     .get = [](const Design& d) { return double(d.recenter.mode); },
     .set = [](Design& d, double v) { d.recenter.mode = RecenterMode(int(v)); }},
    {.path = "added_recenter.step", .label = "Ratchet step", .inQUnits = true,
     .bound = Bound::Positive, .applies = isRatchet,
     .written = [](const Design& d) { return isRatchet(d) || d.recenter.step != Recenter{}.step; },
     .get = [](const Design& d) { return d.recenter.step; },
     .set = [](Design& d, double v) { d.recenter.step = v; }},
    {.path = "operating_point", .label = "Operating point",
     .tooltip = "Where the stable equilibrium is looked for", .inQUnits = true,
     .relation = insideRange, .panel = FieldPanel::Design,
     .get = [](const Design& d) { return d.operatingPoint; },
     .set = [](Design& d, double v) { d.operatingPoint = v; }},
    {.path = "range[0]", .label = "Range start", .panelLabel = "Range from",
     .tooltip = "Lower end of the analysed range of q", .inQUnits = true,
     .panel = FieldPanel::Design,
     .get = [](const Design& d) { return d.range[0]; },
     .set = [](Design& d, double v) { d.range[0] = v; }},
    {.path = "range[1]", .label = "Range end", .panelLabel = "Range to",
     .tooltip = "Upper end of the analysed range of q", .inQUnits = true,
     .relation = rangeOrder, .relationPath = "range", .panel = FieldPanel::Design,
     .get = [](const Design& d) { return d.range[1]; },
     .set = [](Design& d, double v) { d.range[1] = v; }},
    {.path = "excitation.kind", .label = "Excitation kind", .kind = FieldKind::Choice,
     .version = 2, .choices = kExcitationKinds, .written = forceKeys,
     .get = [](const Design& d) { return double(d.excitation.kind); },
     .set = [](Design& d, double v) { d.excitation.kind = ExcitationKind(int(v)); }},
    {.path = "excitation.force", .label = "Force amplitude", .quantity = Quantity::Force,
     .bound = Bound::Positive, .boundNote = " for a force excitation", .version = 2,
     .applies = isForce, .written = forceKeys,
     .get = [](const Design& d) { return d.excitation.force; },
     .set = [](Design& d, double v) { d.excitation.force = v; }},
    {.path = fieldpath::kAmplitude, .label = "Excitation amplitude",
     .tooltip = "Base amplitude Y", .inQUnits = true, .bound = Bound::Positive,
     .panel = FieldPanel::Design, .logScale = true, .applies = isBase,
     .get = [](const Design& d) { return d.excitation.amplitude; },
     .set = [](Design& d, double v) { d.excitation.amplitude = v; }},
    {.path = fieldpath::kFMin, .label = "Lowest frequency", .panelLabel = "Frequency from",
     .tooltip = "FRF grid start", .unit = "Hz", .bound = Bound::Positive,
     .panel = FieldPanel::Design, .logScale = true,
     .get = [](const Design& d) { return d.excitation.fMin; },
     .set = [](Design& d, double v) { d.excitation.fMin = v; }},
    {.path = fieldpath::kFMax, .label = "Highest frequency", .panelLabel = "Frequency to",
     .tooltip = "FRF grid end", .unit = "Hz", .bound = Bound::Positive, .relation = aboveFMin,
     .panel = FieldPanel::Design, .logScale = true,
     .get = [](const Design& d) { return d.excitation.fMax; },
     .set = [](Design& d, double v) { d.excitation.fMax = v; }},
    {.path = "excitation.points", .label = "Frequencies", .kind = FieldKind::Integer,
     .relation = pointCount,
     .get = [](const Design& d) { return double(d.excitation.points); },
     .set = [](Design& d, double v) { d.excitation.points = int(std::clamp(v, -1e9, 1e9)); }},
    {.path = fieldpath::kHarmonics, .label = "Harmonics",
     .tooltip = "Harmonics above the mean in the harmonic balance", .kind = FieldKind::Integer,
     .relation = harmonicCount, .version = 2,
     .written = [](const Design& d) { return d.excitation.harmonics != kDefaultHarmonics; },
     .get = [](const Design& d) { return double(d.excitation.harmonics); },
     .set = [](Design& d, double v) { d.excitation.harmonics = int(std::clamp(v, -1e9, 1e9)); }},
    {.path = "excitation.random.duration", .label = "Random duration", .unit = "s",
     .bound = Bound::Positive, .boundNote = " (s)", .relation = atMostAnHour, .version = 2,
     .exists = hasRandom,
     .get = [](const Design& d) { return hasRandom(d) ? d.excitation.random->duration : 0.0; },
     .set = [](Design& d, double v) { random(d).duration = v; }},
    {.path = "excitation.random.seed", .label = "Random seed", .kind = FieldKind::Integer,
     .bound = Bound::NonNegative, .version = 2, .exists = hasRandom,
     .get = [](const Design& d) {
         return hasRandom(d) ? double(d.excitation.random->seed) : 0.0;
     },
     .set = [](Design& d, double v) {
         random(d).seed = v > 0 ? static_cast<std::uint64_t>(std::min(v, 9007199254740992.0)) : 0;
     }},
};
#pragma GCC diagnostic pop

} // namespace

std::string boundProblem(const DesignField& f, double v) {
    switch (f.bound) {
    case Bound::Positive:
        return v > 0 ? std::string() : "must be positive" + std::string(f.boundNote) + ", got " + fmt(v);
    case Bound::NonNegative:
        return v >= 0 ? std::string() : "must not be negative" + std::string(f.boundNote) + ", got " + fmt(v);
    case Bound::AtLeastOne:
        return v >= 1 ? std::string() : "must be at least 1" + std::string(f.boundNote) + ", got " + fmt(v);
    case Bound::Any: break;
    }
    return {};
}

std::string DesignField::section() const {
    const std::string p = path;
    const auto dot = p.rfind('.');
    return dot == std::string::npos ? std::string() : p.substr(0, dot);
}

std::string DesignField::key() const {
    std::string p = path;
    const auto dot = p.rfind('.');
    if (dot != std::string::npos)
        p = p.substr(dot + 1);
    return p.substr(0, p.find('['));
}

int DesignField::index() const {
    const std::string p = path;
    const auto open = p.find('[');
    return open == std::string::npos ? -1 : std::stoi(p.substr(open + 1));
}

std::string DesignField::choiceText(const Design& d) const {
    const auto i = static_cast<std::size_t>(get(d));
    return i < choices.size() ? choices[i] : "";
}

std::string DesignField::unitFor(Coordinate c) const {
    return c == Coordinate::Rotation && *unitRotation ? unitRotation : unit;
}

std::span<const DesignField> designFields() { return kFields; }

std::span<const char* const> fileTopLevelKeys() {
    static constexpr const char* keys[] = {
        "format",  "version",  "title",          "description",     "payload",
        "gravity", "damping",  "original",       "added",           "added_recenter",
        "operating_point",     "range",          "excitation",      "view"};
    return keys;
}

std::string topKey(std::string_view path) {
    return std::string(path.substr(0, path.find_first_of(".[")));
}

bool holdsDesignFields(std::string_view key) {
    return std::any_of(std::begin(kFields), std::end(kFields),
                       [&](const DesignField& f) { return topKey(f.path) == key; });
}

const DesignField* findDesignField(std::string_view path) {
    for (const DesignField& f : kFields)
        if (path == f.path)
            return &f;
    return nullptr;
}

const DesignField& designField(std::string_view path) {
    if (const DesignField* f = findDesignField(path))
        return *f;
    throw std::logic_error("no design field \"" + std::string(path) + "\"");
}

std::optional<int> choiceIndex(const DesignField& f, std::string_view value) {
    for (std::size_t i = 0; i < f.choices.size(); ++i)
        if (value == f.choices[i])
            return int(i);
    return std::nullopt;
}

std::string_view toString(Coordinate c) { return kCoordinates[int(c)]; }
std::string_view toString(Orientation o) { return kOrientations[int(o)]; }
std::string_view toString(ExcitationKind k) { return kExcitationKinds[int(k)]; }
std::string_view toString(RecenterMode m) { return kRecenterModes[int(m)]; }

std::string fieldProblem(const DesignField& f, const Design& d, std::string* path) {
    if (path)
        *path = f.path;
    if (!f.appliesTo(d) || !f.existsIn(d) || !f.get)
        return {};
    const double v = f.get(d);
    if (f.kind == FieldKind::Number && !std::isfinite(v))
        return "must be a finite number";
    if (f.kind != FieldKind::Choice)
        if (std::string b = boundProblem(f, v); !b.empty())
            return b;
    if (!f.relation)
        return {};
    if (path && *f.relationPath)
        *path = f.relationPath; // the relation names a path of its own ("range" for the pair)
    return f.relation(d);
}

void validateDesignValues(const Design& d) {
    std::string path;
    for (const DesignField& f : kFields)
        if (std::string problem = fieldProblem(f, d, &path); !problem.empty())
            throw DesignError(path, problem);
}

} // namespace isolab

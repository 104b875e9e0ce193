#include "analysis/AxisSummary.hpp"

#include "analysis/Dynamics.hpp"

namespace isolab {

double summaryExcitationHz(const Design& d) {
    return d.excitation.fMin;
}

AxisSummary summarizeDesign(const Design& d) {
    AxisSummary s;
    s.supportedMassKg = d.payload.mass;
    s.excitationHz = summaryExcitationHz(d);
    const Model model = Model::build(d);
    const StaticResult st = analyzeStatics(model);
    s.stability = st.stability;
    if (!st.operatingPoint) {
        s.reason = st.operatingPointReason;
        return s;
    }
    s.fnHz = st.operatingPoint->fnHz;
    FrfOptions o;
    o.method = FrfMethod::Linear;
    o.frequenciesHz = {s.excitationHz};
    const FrfResult frf = linearFrf(model, st, o);
    s.peakFrequencyHz = frf.summary.peakFrequencyHz;
    s.peakTransmissibility = frf.summary.peakTransmissibility;
    s.isolationOnsetHz = frf.summary.isolationOnsetHz;
    if (!frf.up.transmissibility.empty())
        s.transmissibilityAtExcitation = frf.up.transmissibility.front();
    return s;
}

std::vector<AxisSummary> summarizeProject(const MultiAxisDesign& p) {
    std::vector<AxisSummary> out;
    for (Axis a : axesOf(p)) {
        AxisSummary s = summarizeDesign(axisDesign(p, a));
        s.axis = a;
        out.push_back(s);
    }
    return out;
}

} // namespace isolab

#pragma once
// Runs the analyses for the views. Cheap ones (curves, statics, fn vs amplitude, original
// alone) synchronously on every design change — they are what dragging feels like.
#include "analysis/Period.hpp"
#include "analysis/Statics.hpp"
#include "model/Model.hpp"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace isolab {

class Project;

/// Everything the cheap views need, computed from one design.
struct CheapResults {
    std::optional<Model> model; ///< empty when the design is invalid
    QString error;              ///< why it is invalid
    Curves curves;
    StaticResult statics;
    FrequencyCurve fnVsAmplitude;
    std::optional<OperatingPoint> originalAlone;
    QString originalAloneReason;
    std::optional<double> fnAtExcitationHz;
    quint64 generation = 0;
};

/// Pure: computes the cheap results of a design (never throws). With `follow` the operating
/// point is taken in the well that holds it (see analyzeStatics).
CheapResults computeCheapResults(const Design& design, int curvePoints = 601,
                                 int amplitudes = 40, std::optional<double> follow = std::nullopt);

class AnalysisRunner : public QObject {
    Q_OBJECT
public:
    explicit AnalysisRunner(Project* project, QObject* parent = nullptr);
    std::shared_ptr<const CheapResults> cheap() const { return m_cheap; }

public slots:
    void recompute();

signals:
    void cheapReady(std::shared_ptr<const isolab::CheapResults> results);

private:
    Project* m_project;
    std::shared_ptr<const CheapResults> m_cheap;
    std::optional<Design> m_lastDesign; ///< the design m_cheap was computed from
    std::optional<double> m_followQ;    ///< the last operating point (SI), kept through designs without one
    quint64 m_generation = 0;
};

} // namespace isolab

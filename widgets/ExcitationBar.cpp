#include "ExcitationBar.h"

#include "FlowLayout.h"
#include "Units.h"
#include "ValueSpinBox.h"
#include "model/DesignFields.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>

namespace isolab {

ExcitationBar::ExcitationBar(QWidget* parent) : QWidget(parent) {
    // Groups that wrap as a whole onto a second row when the window is narrow.
    auto* flow = new FlowLayout(this);
    auto group = [this, flow](std::initializer_list<QWidget*> widgets) {
        auto* box = new QWidget(this);
        auto* row = new QHBoxLayout(box);
        row->setContentsMargins(0, 0, 0, 0);
        row->setSpacing(4);
        for (QWidget* w : widgets)
            row->addWidget(w);
        flow->addWidget(box);
    };

    m_kind = new QComboBox(this);
    m_kind->setObjectName("excitationKind");
    // In the enum's order (ExcitationKind::Base, Force).
    m_kind->addItem(tr("Base motion"));
    m_kind->addItem(tr("Force"));
    m_kind->setToolTip(tr("Base motion: the floor moves, T = |X|/|Y|.\nForce: a harmonic force "
                          "on the payload (a machine), base fixed, T = |F_T|/F0."));
    m_amplitudeLabel = new QLabel(tr("Y"), this);
    m_amplitude = new ValueSpinBox(this);
    m_amplitude->setObjectName("amplitude");
    m_amplitude->setRange(1e-9, 1e9);
    m_amplitude->setToolTip(tr("Base excitation amplitude Y"));
    m_forceLabel = new QLabel(tr("F0"), this);
    m_force = new ValueSpinBox(this);
    m_force->setObjectName("force");
    m_force->setRange(1e-9, 1e12);
    m_force->setToolTip(tr("Amplitude F0 of the harmonic force on the payload"));
    m_fMin = new ValueSpinBox(this);
    m_fMin->setObjectName("fMin");
    m_fMin->setRange(1e-4, 1e5);
    m_fMin->setSuffix(tr(" Hz"));
    m_fMax = new ValueSpinBox(this);
    m_fMax->setObjectName("fMax");
    m_fMax->setRange(1e-4, 1e5);
    m_fMax->setSuffix(tr(" Hz"));
    m_points = new QSpinBox(this);
    m_points->setObjectName("points");
    m_points->setRange(2, 5000);
    m_points->setToolTip(tr("Number of log-spaced frequencies of the linear curve and the "
                            "time-domain sweep"));
    m_harmonics = new QSpinBox(this);
    m_harmonics->setObjectName("harmonics");
    m_harmonics->setRange(1, kMaxHarmonics);
    m_harmonics->setToolTip(tr("Harmonics above the mean in the harmonic balance (the nonlinear "
                               "curve); more follow a stronger nonlinearity"));
    for (QAbstractSpinBox* b : std::initializer_list<QAbstractSpinBox*>{
             m_amplitude, m_force, m_fMin, m_fMax, m_points, m_harmonics}) {
        b->setKeyboardTracking(false);
        b->setMinimumWidth(60);
    }
    m_harmonics->setMinimumWidth(44);
    m_dbBox = new QCheckBox(tr("dB"), this);
    m_timeBox = new QCheckBox(tr("Time domain"), this);
    m_timeBox->setChecked(true);
    m_timeBox->setToolTip(tr("Stepped-sine sweeps up and down off the GUI thread after each "
                             "edit: the independent check of the harmonic balance"));

    group({m_kind, m_amplitudeLabel, m_amplitude, m_forceLabel, m_force});
    group({new QLabel(tr("f"), this), m_fMin, new QLabel(tr("…"), this), m_fMax});
    group({new QLabel(tr("points"), this), m_points, new QLabel(tr("H"), this), m_harmonics});
    group({m_dbBox, m_timeBox});
    showKind(ExcitationKind::Base);

    auto edited = [this](ValueSpinBox* box, const char* path, const double* factor) {
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, path, factor](double v) {
            if (!m_updating)
                emit valueEdited(QString::fromLatin1(path), v / *factor);
        });
    };
    static const double one = 1.0;
    edited(m_fMin, fieldpath::kFMin, &one);
    edited(m_fMax, fieldpath::kFMax, &one);
    edited(m_amplitude, fieldpath::kAmplitude, &m_amplitudeFactor);
    edited(m_force, fieldpath::kForce, &m_forceFactor);
    connect(m_points, &QSpinBox::valueChanged, this, [this](int n) {
        if (!m_updating)
            emit pointsEdited(n);
    });
    connect(m_harmonics, &QSpinBox::valueChanged, this, [this](int n) {
        if (!m_updating)
            emit harmonicsEdited(n);
    });
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (m_updating || i < 0)
            return;
        showKind(ExcitationKind(i));
        emit kindEdited(ExcitationKind(i));
    });
    connect(m_dbBox, &QCheckBox::toggled, this, &ExcitationBar::dbToggled);
    connect(m_timeBox, &QCheckBox::toggled, this, &ExcitationBar::timeDomainToggled);
}

void ExcitationBar::setExcitation(const Excitation& e, Coordinate coordinate) {
    const auto u = units::forCoordinate(coordinate);
    const auto fu = units::forQuantity(Quantity::Force, coordinate);
    m_updating = true;
    m_amplitudeFactor = u.factor;
    m_forceFactor = fu.factor;
    m_amplitude->setSuffix(QLatin1Char(' ') + u.symbol);
    m_amplitude->setValue(e.amplitude * u.factor);
    m_force->setSuffix(QLatin1Char(' ') + fu.symbol);
    m_force->setValue(e.force * fu.factor);
    m_fMin->setValue(e.fMin);
    m_fMax->setValue(e.fMax);
    m_points->setValue(e.points);
    m_harmonics->setValue(e.harmonics);
    m_kind->setCurrentIndex(int(e.kind));
    showKind(e.kind);
    m_updating = false;
}

void ExcitationBar::showKind(ExcitationKind kind) {
    const bool force = kind == ExcitationKind::Force;
    m_amplitudeLabel->setVisible(!force);
    m_amplitude->setVisible(!force);
    m_forceLabel->setVisible(force);
    m_force->setVisible(force);
}

ExcitationKind ExcitationBar::kind() const { return ExcitationKind(m_kind->currentIndex()); }
bool ExcitationBar::isDb() const { return m_dbBox->isChecked(); }
bool ExcitationBar::timeDomainEnabled() const { return m_timeBox->isChecked(); }

void ExcitationBar::setDb(bool db) {
    if (m_dbBox->isChecked() != db)
        m_dbBox->setChecked(db);
}

} // namespace isolab

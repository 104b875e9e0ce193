#pragma once
// Comfort & criteria under a random base excitation: the floor (base) and payload acceleration
// spectra, weighted and unweighted; the ISO 2631-1 figures (a_w, SEAT %, stroke) with the
// time-domain check beside them (VDV, crest factor, largest stroke); the one-third-octave band
// velocities against the VC curves with the class met; and the editable floor spectrum.
#include "analysis/Comfort.hpp"

#include <QWidget>

#include <optional>

class QComboBox;
class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTableWidget;

namespace isolab {

class ComfortView : public QWidget {
    Q_OBJECT
public:
    explicit ComfortView(QWidget* parent = nullptr);

    /// The linear figures and spectra of the design shown (status "ok"), or why there are none.
    void setLinear(const ComfortResult& r, double fnHz);
    /// No figures: `reason` is shown (an invalid or unstable design).
    void clearLinear(const QString& reason);
    /// The time-domain figures, or a line saying what happens instead (running, off, …).
    void setTime(const std::optional<ComfortTime>& t, const QString& note = {});
    /// Progress of the background run in [0, 1]; negative: idle (bar hidden).
    void setProgress(double fraction);
    /// The spectrum of the design, or none (the table then offers to add one).
    void setSpectrum(const std::optional<RandomExcitation>& r);
    /// A message under the table (a refused edit).
    void showEditMessage(const QString& text);

    /// Auto (by orientation), Wk or Wd.
    std::optional<Weighting> weightingChoice() const;

    QCustomPlot* spectraPlot() const { return m_spectra; }
    QCustomPlot* vcPlot() const { return m_vc; }
    QTableWidget* table() const { return m_table; }
    QString figuresText() const;
    QString timeText() const;

    /// Draws the spectra of `r` on `plot` (used by the report too).
    static void drawSpectra(QCustomPlot* plot, const ComfortResult& r);
    /// Draws the band velocities of `r` against the VC lines, the class met in the title.
    static void drawVc(QCustomPlot* plot, const ComfortResult& r);

signals:
    void weightingChanged();
    /// The table was edited into a valid spectrum: [f_hz, S] pairs, increasing f, S > 0.
    void spectrumEdited(const std::vector<std::array<double, 2>>& psd);
    /// The table holds something that is not a spectrum: the reason.
    void spectrumRefused(const QString& reason);
    void addSpectrumRequested();
    void removeSpectrumRequested();
    void importRequested();
    void cancelRequested();
    void runRequested();

private:
    void tableEdited();
    void setRow(int row, double f, double s);

    QComboBox* m_weighting;
    QLabel* m_figures;
    QLabel* m_time;
    QProgressBar* m_progress;
    QPushButton* m_cancel;
    QPushButton* m_run;
    QCustomPlot* m_spectra;
    QCustomPlot* m_vc;
    QTableWidget* m_table;
    QLabel* m_editMessage;
    QPushButton* m_addRow;
    QPushButton* m_removeRow;
    QPushButton* m_import;
    QPushButton* m_addSpectrum;
    QPushButton* m_removeSpectrum;
    bool m_filling = false;
};

} // namespace isolab

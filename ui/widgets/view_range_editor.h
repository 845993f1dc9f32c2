#pragma once
// The view: the x and y ranges of the plot, which two state components are drawn (for a system
// of more than two), and logarithmic axes (Robertson's concentrations span ten decades). A bad
// entry is marked where it was typed and the view stays as it was.

#include "fieldlab/scene.h"

#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;

namespace fieldlab {

class ViewRangeEditor : public QWidget {
    Q_OBJECT

public:
    explicit ViewRangeEditor(QWidget *parent = nullptr);

    /// Shows a view (after a pan, a zoom, Fit or a new scene) without emitting viewEdited.
    void showView(const ViewDef &view, const QStringList &variables);
    const ViewDef &view() const { return m_view; }

    /// The view the entries describe; false with a sentence naming what is wrong, and in badEntry
    /// the range entry at fault (0 x from, 1 x to, 2 y from, 3 y to; −1 for none).
    static bool parseView(const ViewDef &base, const std::array<QString, 4> &ranges, const std::array<int, 2> &axes,
                          const std::array<bool, 2> &logScale, int dimension, ViewDef &out, QString &error,
                          int *badEntry = nullptr);

    QLineEdit *rangeEdit(int i) const { return m_ranges[std::size_t(i)]; } ///< 0 x min, 1 x max, 2 y min, 3 y max
    QComboBox *axisCombo(int i) const { return m_axes[std::size_t(i)]; }
    QCheckBox *logCheck(int i) const { return m_log[std::size_t(i)]; }
    QString error() const;

signals:
    void viewEdited(const fieldlab::ViewDef &view);

private:
    void takeEntries();

    std::array<QLineEdit *, 4> m_ranges{};
    std::array<QComboBox *, 2> m_axes{};
    std::array<QCheckBox *, 2> m_log{};
    QLabel *m_error;
    ViewDef m_view;
    bool m_showing = false;
};

} // namespace fieldlab

#include "widgets/view_range_editor.h"

#include "widgets/number_edit.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>

#include <cmath>

namespace fieldlab {

ViewRangeEditor::ViewRangeEditor(QWidget *parent) : QWidget(parent)
{
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    const QStringList names = {tr("x from"), tr("to"), tr("y from"), tr("to")};
    for (int i = 0; i < 4; ++i) {
        m_ranges[std::size_t(i)] = new QLineEdit(this);
        m_ranges[std::size_t(i)]->setAccessibleName(names[i]);
        grid->addWidget(new QLabel(names[i], this), i / 2, (i % 2) * 2);
        grid->addWidget(m_ranges[std::size_t(i)], i / 2, (i % 2) * 2 + 1);
        connect(m_ranges[std::size_t(i)], &QLineEdit::editingFinished, this, &ViewRangeEditor::takeEntries);
    }
    for (int a = 0; a < 2; ++a) {
        m_axes[std::size_t(a)] = new QComboBox(this);
        m_axes[std::size_t(a)]->setToolTip(a == 0 ? tr("The state component drawn horizontally")
                                                  : tr("The state component drawn vertically"));
        m_log[std::size_t(a)] = new QCheckBox(tr("log"), this);
        m_log[std::size_t(a)]->setToolTip(tr("Logarithmic axis (the range must be positive)"));
        grid->addWidget(new QLabel(a == 0 ? tr("horizontal") : tr("vertical"), this), 2 + a, 0);
        grid->addWidget(m_axes[std::size_t(a)], 2 + a, 1, 1, 2);
        grid->addWidget(m_log[std::size_t(a)], 2 + a, 3);
        connect(m_axes[std::size_t(a)], &QComboBox::currentIndexChanged, this, &ViewRangeEditor::takeEntries);
        connect(m_log[std::size_t(a)], &QCheckBox::toggled, this, &ViewRangeEditor::takeEntries);
    }
    m_error = new QLabel(this);
    m_error->setStyleSheet(QStringLiteral("color: #b22a00"));
    m_error->setWordWrap(true);
    m_error->hide();
    grid->addWidget(m_error, 4, 0, 1, 4);
}

QString ViewRangeEditor::error() const { return m_error->isVisible() ? m_error->text() : QString(); }

void ViewRangeEditor::showView(const ViewDef &view, const QStringList &variables)
{
    m_showing = true;
    m_view = view;
    const std::array<double, 4> values = {view.x[0], view.x[1], view.y[0], view.y[1]};
    for (int i = 0; i < 4; ++i) {
        m_ranges[std::size_t(i)]->setText(QString::number(values[std::size_t(i)], 'g', 6));
        m_ranges[std::size_t(i)]->setStyleSheet(QString());
    }
    for (int a = 0; a < 2; ++a) {
        QComboBox *combo = m_axes[std::size_t(a)];
        const QSignalBlocker block(combo);
        combo->clear();
        combo->addItems(variables);
        combo->setCurrentIndex(view.axes[std::size_t(a)]);
        // Choosing the axes matters only when there are more components than two.
        combo->setEnabled(variables.size() > 2);
        const QSignalBlocker blockLog(m_log[std::size_t(a)]);
        m_log[std::size_t(a)]->setChecked(view.logScale[std::size_t(a)]);
    }
    m_error->hide();
    m_showing = false;
}

bool ViewRangeEditor::parseView(const ViewDef &base, const std::array<QString, 4> &ranges, const std::array<int, 2> &axes,
                                const std::array<bool, 2> &logScale, int dimension, ViewDef &out, QString &error,
                                int *badEntry)
{
    if (badEntry != nullptr)
        *badEntry = -1;
    static const char *const names[] = {QT_TR_NOOP("x from"), QT_TR_NOOP("x to"), QT_TR_NOOP("y from"),
                                        QT_TR_NOOP("y to")};
    std::array<double, 4> v{};
    for (std::size_t i = 0; i < 4; ++i) {
        if (!NumberEdit::parse(ranges[i], v[i])) {
            if (badEntry != nullptr)
                *badEntry = int(i);
            error = tr("%1: '%2' is not a number").arg(tr(names[i]), ranges[i]);
            return false;
        }
    }
    for (std::size_t a = 0; a < 2; ++a) {
        const double lo = v[2 * a], hi = v[2 * a + 1];
        const char *axis = a == 0 ? "x" : "y";
        if (!(hi > lo)) {
            if (badEntry != nullptr)
                *badEntry = int(2 * a + 1);
            error = tr("%1: the range must end above where it starts (%2 to %3)").arg(QLatin1String(axis)).arg(lo).arg(hi);
            return false;
        }
        if (logScale[a] && !(lo > 0)) {
            if (badEntry != nullptr)
                *badEntry = int(2 * a);
            error = tr("%1: a logarithmic axis needs a positive range (it starts at %2)").arg(QLatin1String(axis)).arg(lo);
            return false;
        }
        if (axes[a] < 0 || axes[a] >= dimension) {
            error = tr("%1: component %2 does not exist (the state has %3)").arg(QLatin1String(axis)).arg(axes[a]).arg(dimension);
            return false;
        }
    }
    out = base;
    out.x = {v[0], v[1]};
    out.y = {v[2], v[3]};
    out.axes = axes;
    out.logScale = logScale;
    return true;
}

void ViewRangeEditor::takeEntries()
{
    if (m_showing)
        return;
    const std::array<QString, 4> ranges = {m_ranges[0]->text(), m_ranges[1]->text(), m_ranges[2]->text(),
                                           m_ranges[3]->text()};
    const std::array<int, 2> axes = {m_axes[0]->currentIndex(), m_axes[1]->currentIndex()};
    const std::array<bool, 2> logScale = {m_log[0]->isChecked(), m_log[1]->isChecked()};
    ViewDef view;
    QString error;
    int bad = -1;
    if (!parseView(m_view, ranges, axes, logScale, std::max(2, m_axes[0]->count()), view, error, &bad)) {
        m_error->setText(error);
        m_error->show();
        for (int i = 0; i < 4; ++i)
            m_ranges[std::size_t(i)]->setStyleSheet(i == bad ? QStringLiteral("background-color: #fde0dc") : QString());
        return;
    }
    m_error->hide();
    for (QLineEdit *edit : m_ranges)
        edit->setStyleSheet(QString());
    if (view.x == m_view.x && view.y == m_view.y && view.axes == m_view.axes && view.logScale == m_view.logScale)
        return;
    m_view = view;
    emit viewEdited(m_view);
}

} // namespace fieldlab

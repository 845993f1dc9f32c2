#include "widgets/integrators_panel.h"

#include "fieldlab/methods.h"
#include "render/integrator_pen.h"
#include "render/run_status_label.h"
#include "widgets/plots/stability_region_plot.h"
#include "widgets/step_size_editor.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace fieldlab {

namespace {

enum Column { Enabled, Colour, Method, Step, Adaptive, Tol, Newton, Status, Steps, Rejected, Evals, Time, EndError, ColumnCount };

QString number(double v) { return QString::number(v, 'g', 3); }

/// The row's swatch: filled with exactly the curve's colour; a later row of the same colour also
/// shows its curve's dash pattern, in white across the middle.
void showSwatch(QPushButton *button, const std::vector<IntegratorDef> &integrators, std::size_t row)
{
    const IntegratorStyle style = integratorStyle(integrators, row);
    // With a border of its own the style sheet paints the button flat: the swatch is the curve's
    // colour exactly, not the style's shaded bevel over it.
    button->setStyleSheet(QStringLiteral("background-color: %1; border: 1px solid #505050; border-radius: 2px")
                              .arg(QString::fromStdString(style.color)));
    button->setIcon(QIcon());
    if (style.variant > 0) {
        QPixmap pixmap(28, 12);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        QPen pen(Qt::white, 3, Qt::SolidLine, Qt::FlatCap);
        pen.setDashPattern(variantDashes(style.variant));
        p.setPen(pen);
        p.drawLine(QPointF(0, 6), QPointF(28, 6));
        p.end();
        button->setIcon(QIcon(pixmap));
        button->setIconSize(pixmap.size());
    }
    button->setToolTip(integrators[row].color.empty()
                           ? IntegratorsPanel::tr("The colour of %1, the same in every lesson").arg(QString::fromStdString(integrators[row].solver.method))
                           : IntegratorsPanel::tr("This scene's colour for the row"));
}

/// The one tolerance the Tol cell shows: tol, or rtol of a mixed tolerance (atol may differ).
double shownTolerance(const SolverDef &s) { return s.tolerance.mode == ToleranceMode::Absolute ? s.tolerance.tol : s.tolerance.rtol; }

/// What the h cell shows for h = 0, an adaptive method choosing its own first step.
constexpr double kShownAutomaticH = 0.01;

} // namespace

IntegratorsPanel::IntegratorsPanel(QWidget *parent) : QWidget(parent)
{
    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setHorizontalHeaderLabels({tr("On"), tr("Colour"), tr("Method"), tr("h"), tr("Adaptive"), tr("Tolerance"),
                                        tr("Newton"), tr("Status"), tr("Steps"), tr("Rejected"), tr("f evals"),
                                        tr("Time"), tr("End error")});
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_add = new QPushButton(tr("Add integrator"), this);
    m_remove = new QPushButton(tr("Remove"), this);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_add);
    buttons->addWidget(m_remove);
    buttons->addStretch();
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_table);
    layout->addLayout(buttons);
    connect(m_add, &QPushButton::clicked, this, &IntegratorsPanel::integratorAddRequested);
    connect(m_table, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row >= 0)
            emit integratorSelected(row);
    });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        const int row = m_table->currentRow();
        if (row >= 0)
            emit integratorRemoveRequested(row);
    });
}

void IntegratorsPanel::setIntegrators(const std::vector<IntegratorDef> &integrators)
{
    m_building = true;
    m_integrators = integrators;
    m_unstable.assign(integrators.size(), false);
    m_table->setRowCount(int(integrators.size()));
    for (int row = 0; row < int(integrators.size()); ++row)
        buildRow(row, integrators[std::size_t(row)]);
    m_building = false;
}

void IntegratorsPanel::buildRow(int row, const IntegratorDef &integrator)
{
    const SolverDef &s = integrator.solver;
    auto *enabled = new QCheckBox;
    enabled->setChecked(integrator.enabled);
    m_table->setCellWidget(row, Enabled, enabled);
    auto *colour = new QPushButton;
    colour->setFixedWidth(36);
    showSwatch(colour, m_integrators, std::size_t(row));
    colour->setAccessibleName(tr("Colour"));
    m_table->setCellWidget(row, Colour, colour);
    auto *method = new QComboBox;
    for (const MethodInfo &m : methodCatalog())
        method->addItem(QString::fromStdString(m.name));
    method->setCurrentText(QString::fromStdString(s.method));
    m_table->setCellWidget(row, Method, method);
    auto *h = new StepSizeEditor;
    h->setValue(s.h > 0 ? s.h : kShownAutomaticH);
    m_table->setCellWidget(row, Step, h);
    auto *adaptive = new QCheckBox;
    adaptive->setChecked(isAdaptive(s));
    m_table->setCellWidget(row, Adaptive, adaptive);
    // The tolerance: a logarithmic slider beside an exact entry (one value for atol and rtol).
    auto *tol = new StepSizeEditor(StepSizeEditor::Quantity::Tolerance);
    tol->setValue(shownTolerance(s));
    tol->setHint(tr("Tolerance (%1)").arg(QString::fromUtf8(s.tolerance.normName())));
    m_table->setCellWidget(row, Tol, tol);
    auto *newton = new QComboBox;
    newton->addItems({tr("full", "Newton iteration"), tr("linearized", "Newton iteration")});
    newton->setCurrentIndex(s.newton.mode == NewtonMode::Full ? 0 : 1);
    m_table->setCellWidget(row, Newton, newton);
    for (int c = Status; c < ColumnCount; ++c) {
        auto *item = new QTableWidgetItem;
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        m_table->setItem(row, c, item);
    }
    // Settings that do not apply to this method are shown but greyed out.
    const MethodInfo *info = findMethod(s.method);
    tol->setEnabled(isAdaptive(s));
    newton->setEnabled(info != nullptr && info->solvesByNewton());
    adaptive->setEnabled(info == nullptr || !(info->adaptiveOnly || info->fixedOnly));
    auto edited = [this, row] { emitRow(row); };
    connect(enabled, &QCheckBox::toggled, this, edited);
    connect(method, &QComboBox::currentTextChanged, this, edited);
    connect(h, &StepSizeEditor::valueChanged, this, edited);
    connect(adaptive, &QCheckBox::toggled, this, edited);
    connect(tol, &StepSizeEditor::valueChanged, this, edited);
    connect(newton, &QComboBox::currentIndexChanged, this, edited);
    connect(colour, &QPushButton::clicked, this, [this, row, colour] {
        const QColor chosen = QColorDialog::getColor(integratorColor(m_integrators, std::size_t(row)), this);
        if (!chosen.isValid())
            return;
        m_integrators[std::size_t(row)].color = chosen.name().toStdString();
        showSwatch(colour, m_integrators, std::size_t(row));
        emitRow(row);
    });
}

void IntegratorsPanel::emitRow(int row)
{
    if (m_building || row < 0 || row >= int(m_integrators.size()))
        return;
    IntegratorDef integrator = m_integrators[std::size_t(row)];
    SolverDef &s = integrator.solver;
    integrator.enabled = qobject_cast<QCheckBox *>(m_table->cellWidget(row, Enabled))->isChecked();
    s.method = qobject_cast<QComboBox *>(m_table->cellWidget(row, Method))->currentText().toStdString();
    // The h and tolerance editors hold their values exactly; the tolerance cell shows one value
    // for atol and rtol: it is taken only when the cell changed, so that editing one setting
    // never changes another.
    auto *hEditor = qobject_cast<StepSizeEditor *>(m_table->cellWidget(row, Step));
    if (hEditor->value() != (s.h > 0 ? s.h : kShownAutomaticH))
        s.h = hEditor->value(); // h = 0 (an adaptive method's own first step) stays until edited
    const MethodInfo *info = findMethod(s.method);
    auto *adaptiveBox = qobject_cast<QCheckBox *>(m_table->cellWidget(row, Adaptive));
    if (info != nullptr && s.method != m_integrators[std::size_t(row)].solver.method) {
        // A method picked takes its default mode, by the rule of the scene files and the CLI.
        const QSignalBlocker block(adaptiveBox);
        adaptiveBox->setChecked(adaptiveByDefault(*info));
    }
    // The box is greyed out where the method has one mode (radau5 adaptive, ab4 and abm4 fixed).
    s.adaptive = info != nullptr && info->fixedOnly ? false : adaptiveBox->isChecked() || (info != nullptr && info->adaptiveOnly);
    if (!s.adaptive && s.h <= 0)
        s.h = hEditor->value(); // an adaptive run's automatic first step, now fixed: the h shown
    // A bad tolerance entry is refused by the editor, which keeps the previous one.
    const double tol = qobject_cast<StepSizeEditor *>(m_table->cellWidget(row, Tol))->value();
    if (tol != shownTolerance(s)) {
        if (s.tolerance.mode == ToleranceMode::Absolute)
            s.tolerance.tol = tol;
        else
            s.tolerance.atol = s.tolerance.rtol = tol;
    }
    s.newton.mode = qobject_cast<QComboBox *>(m_table->cellWidget(row, Newton))->currentIndex() == 0 ? NewtonMode::Full
                                                                                                    : NewtonMode::Linearized;
    m_integrators[std::size_t(row)] = integrator;
    m_table->cellWidget(row, Tol)->setEnabled(isAdaptive(s));
    m_table->cellWidget(row, Newton)->setEnabled(info != nullptr && info->solvesByNewton());
    m_table->cellWidget(row, Adaptive)->setEnabled(info == nullptr || !(info->adaptiveOnly || info->fixedOnly));
    emit integratorEdited(row, integrator);
}

void IntegratorsPanel::showStatistics(const Scene &scene, const ComputeEngine &engine)
{
    for (int row = 0; row < m_table->rowCount() && row < int(scene.integrators.size()); ++row) {
        RunStats total;
        int runs = 0;
        RunStatus status = RunStatus::Ok;
        double endError = 0;
        std::size_t errorSeed = 0; // the seed whose run ends farthest from its exact solution
        bool haveError = false;
        for (const auto &[key, outcome] : engine.outcomes()) {
            if (int(key.first) != row)
                continue;
            ++runs;
            total += outcome->result.stats;
            if (outcome->result.status != RunStatus::Ok)
                status = outcome->result.status;
            const Trajectory *exact = engine.reference(key.second);
            if (exact != nullptr && exact->size() > 0 && outcome->trajectory.size() > 0 &&
                outcome->result.status == RunStatus::Ok) {
                const Vector a = outcome->trajectory.state(outcome->trajectory.size() - 1);
                const Vector b = exact->state(exact->size() - 1);
                if (!haveError || (a - b).norm() > endError) {
                    endError = (a - b).norm();
                    errorSeed = key.second;
                }
                haveError = true;
            }
        }
        auto set = [&](int column, const QString &text) { m_table->item(row, column)->setText(text); };
        // "…" is a run on its way: a row switched off has none coming.
        const bool enabled = scene.integrators[std::size_t(row)].enabled;
        set(Status, !enabled ? tr("off") : runs == 0 ? QStringLiteral("…") : runStatusLabel(status));
        set(Steps, QString::number(total.accepted));
        // A multistep method cannot start alone: say which of its steps were its one-step starter's.
        m_table->item(row, Steps)
            ->setToolTip(total.starterSteps > 0
                             ? tr("%1 accepted steps, of which %2 by the RK4 starter (at the start, after each event "
                                  "and each change of step)")
                                   .arg(total.accepted)
                                   .arg(total.starterSteps)
                             : QString());
        set(Rejected, QString::number(total.rejected));
        set(Evals, QString::number(total.fEvals));
        set(Time, tr("%1 ms").arg(total.wallSeconds * 1e3, 0, 'f', 2));
        // The largest over the seeds, and whose it is: the cell names the seed when there are several.
        const bool severalSeeds = scene.seeds.size() > 1;
        set(EndError, !haveError     ? QStringLiteral("—")
                      : severalSeeds ? tr("%1 (seed %2)", "end error").arg(number(endError)).arg(errorSeed + 1)
                                     : number(endError));
        m_table->item(row, EndError)
            ->setToolTip(!haveError     ? QString()
                         : severalSeeds ? tr("End error at seed %1: %2, the distance at the end from the exact or reference "
                                             "solution (the largest of the %3 seeds)")
                                              .arg(errorSeed + 1)
                                              .arg(number(endError))
                                              .arg(scene.seeds.size())
                                        : tr("End error: %1, the distance at the end from the exact or reference solution").arg(number(endError)));
        m_table->item(row, Status)->setForeground(status == RunStatus::Ok ? QColor(0, 110, 60) : QColor(190, 40, 20));
        showStability(row, scene, engine);
    }
}

QString IntegratorsPanel::stabilityText(const StabilityReport &r)
{
    if (!r.checked && r.notChecked.empty())
        return {}; // the run did not start: its status says why
    if (!r.checked)
        return tr("Stability not checked: %1").arg(QString::fromStdString(r.notChecked));
    QStringList lines;
    if (r.unstable) {
        const StabilityFinding &f = *r.unstable;
        lines << (r.adaptive ? tr("Unstable steps from t = %1: λ = %2, h = %3, |R(hλ)| = %4 > 1, and the growth "
                                  "outside the stability region passed ×%5 despite the error control (see the "
                                  "Stability tab)")
                                   .arg(number(f.t), StabilityRegionPlot::complexText(f.lambda), number(f.h), number(f.amplification))
                                   .arg(kAdaptiveGrowthBound)
                             : tr("Unstable steps from t = %1: λ = %2, h = %3, |R(hλ)| = %4 > 1 while the exact "
                                  "solution does not grow: the step amplifies errors (see the Stability tab)")
                                   .arg(number(f.t), StabilityRegionPlot::complexText(f.lambda), number(f.h), number(f.amplification)));
    } else if (r.heldAtLimit) {
        lines << tr("h held at the stability limit by the error control: %1 of %2 steps outside the region, their "
                    "growth bounded (at most ×%3)")
                     .arg(r.outsideSteps)
                     .arg(r.checkedSteps)
                     .arg(number(r.peakGrowth));
    }
    if (r.grows)
        lines << tr("The problem itself grows here: λ = %1 at t = %2 (|R(hλ)| = %3, the exact solution's e^(Re hλ) "
                    "= %4): not an instability of the method")
                     .arg(StabilityRegionPlot::complexText(r.grows->lambda), number(r.grows->t), number(r.grows->amplification),
                          number(r.grows->flowGrowth));
    if (r.stride > 1)
        lines << tr("(one step in %1 checked)").arg(r.stride);
    return lines.join(QLatin1Char('\n'));
}

void IntegratorsPanel::showStability(int row, const Scene &scene, const ComputeEngine &engine)
{
    // The first seed whose run is unstable, else every seed's note; the seed is named when there are several.
    bool unstable = false;
    QStringList notes;
    for (const auto &[key, outcome] : engine.outcomes()) {
        if (int(key.first) != row)
            continue;
        const QString text = stabilityText(outcome->stability);
        const QString note = scene.seeds.size() > 1 ? tr("Seed %1: %2").arg(key.second + 1).arg(text) : text;
        if (outcome->stability.unstable && !unstable) {
            unstable = true;
            notes.clear();
        }
        if (!text.isEmpty() && (!unstable || outcome->stability.unstable) && notes.size() < 3)
            notes << note;
    }
    m_unstable[std::size_t(row)] = unstable;
    QTableWidgetItem *item = m_table->item(row, Status);
    if (unstable)
        item->setText(item->text() + QStringLiteral(" ⚠"));
    item->setToolTip(notes.join(QStringLiteral("\n\n")));
    if (unstable)
        item->setForeground(QColor(190, 40, 20));
}

QString IntegratorsPanel::stabilityNote(int row) const
{
    return row >= 0 && row < m_table->rowCount() ? m_table->item(row, Status)->toolTip() : QString();
}

bool IntegratorsPanel::hasStabilityWarning(int row) const
{
    return row >= 0 && std::size_t(row) < m_unstable.size() && m_unstable[std::size_t(row)];
}

} // namespace fieldlab

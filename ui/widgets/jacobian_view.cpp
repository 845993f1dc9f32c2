#include "widgets/jacobian_view.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/expression_system.h"

#include <Eigen/Eigenvalues>

#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

/// Beyond this many components the formulas are listed (the nonzero ones) instead of tabled.
constexpr int kTabledComponents = 6;
/// Nor when an entry is longer than this (characters): a wide table would widen the dock.
constexpr qsizetype kTabledLength = 14;
/// Beyond this many components J is not evaluated here (an n-body state: the panel would be a wall).
constexpr int kMaxEvaluated = 64;

QString number(double v) { return QString::number(v, 'g', 6); }

/// J as an HTML table with the variables as row (fᵢ) and column (xⱼ) headings.
QString table(const std::vector<std::string> &variables, const std::vector<QString> &cells)
{
    const std::size_t n = variables.size();
    QString html = QStringLiteral("<table cellspacing=\"0\" cellpadding=\"3\"><tr><td></td>");
    for (const std::string &v : variables)
        html += QStringLiteral("<td><i>∂/∂%1</i></td>").arg(QString::fromStdString(v).toHtmlEscaped());
    html += QStringLiteral("</tr>");
    for (std::size_t i = 0; i < n; ++i) {
        html += QStringLiteral("<tr><td><i>d%1/dt</i></td>").arg(QString::fromStdString(variables[i]).toHtmlEscaped());
        for (std::size_t j = 0; j < n; ++j)
            html += QStringLiteral("<td>%1</td>").arg(cells[i * n + j].toHtmlEscaped());
        html += QStringLiteral("</tr>");
    }
    return html + QStringLiteral("</table>");
}

/// The nonzero entries one a line, for a system too wide to table.
QString list(const std::vector<std::string> &variables, const std::vector<QString> &cells, const QString &zero)
{
    const std::size_t n = variables.size();
    QStringList lines;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (cells[i * n + j] != zero)
                lines << QStringLiteral("∂f%1/∂%2 = %3")
                             .arg(i + 1)
                             .arg(QString::fromStdString(variables[j]), cells[i * n + j])
                             .toHtmlEscaped();
    return lines.join(QStringLiteral("<br>"));
}

/// A table while it fits the dock (few components, short entries), the nonzero entries listed otherwise.
QString cellsOf(const std::vector<std::string> &variables, const std::vector<QString> &cells, const QString &zero)
{
    const bool narrow = std::all_of(cells.begin(), cells.end(), [](const QString &c) { return c.size() <= kTabledLength; });
    return int(variables.size()) <= kTabledComponents && narrow ? table(variables, cells) : list(variables, cells, zero);
}

} // namespace

JacobianView::JacobianView(QWidget *parent) : QGroupBox(tr("Jacobian"), parent)
{
    auto *layout = new QVBoxLayout(this);
    m_symbolic = new QLabel(this);
    m_symbolic->setWordWrap(true);
    m_symbolic->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_symbolic->setObjectName(QStringLiteral("jacobian-formulas"));
    layout->addWidget(m_symbolic);
    m_point = new QComboBox(this);
    m_point->setObjectName(QStringLiteral("jacobian-point"));
    m_point->setToolTip(tr("Where J is evaluated: a seed, or an equilibrium shown in the view"));
    layout->addWidget(m_point);
    m_numbersLabel = new QLabel(this);
    m_numbersLabel->setWordWrap(true);
    m_numbersLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_numbersLabel);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setObjectName(QStringLiteral("jacobian-summary"));
    layout->addWidget(m_summary);
    connect(m_point, &QComboBox::currentIndexChanged, this, [this] { evaluatePoint(); });
}

JacobianView::~JacobianView() = default;

QString JacobianView::problem() const { return m_problem; }

int JacobianView::pointCount() const { return m_point->count(); }

int JacobianView::currentPoint() const { return m_point->currentIndex(); }

QString JacobianView::summary() const { return m_summary->text(); }

void JacobianView::setField(const FieldDef &field, const System *system, double t)
{
    m_t = t;
    m_entries.clear();
    m_problem.clear();
    m_fromPreset = false;
    m_system = system != nullptr ? system->clone() : nullptr;
    m_variables = m_system ? m_system->variableNames() : std::vector<std::string>{};
    // A particle scene's state is 4N positions and velocities: its J is no lesson's subject.
    setVisible(m_system != nullptr && !std::holds_alternative<ParticlesDef>(field) &&
               m_system->dimension() <= kMaxEvaluated);
    if (const auto *typed = dynamic_cast<const ExpressionSystem *>(m_system.get())) {
        if (const SymbolicJacobian *j = typed->symbolicJacobian())
            m_entries = j->entries;
        else
            m_problem = tr("finite differences: %1").arg(QString::fromStdString(typed->jacobianProblem()));
    } else if (const auto *preset = std::get_if<PresetFieldDef>(&field)) {
        // The compiled preset has its own analytic J; its formulas are those of its typed twin.
        const PresetInfo *info = findPreset(preset->name);
        try {
            if (info == nullptr || info->formula.empty())
                throw std::invalid_argument("no formula");
            const ExpressionSystem twin(expressionOfPreset(preset->name, preset->parameters));
            if (const SymbolicJacobian *j = twin.symbolicJacobian()) {
                m_entries = j->entries;
                m_fromPreset = true;
            } else {
                m_problem = tr("finite differences: %1").arg(QString::fromStdString(twin.jacobianProblem()));
            }
        } catch (const std::exception &) {
            m_problem = tr("compiled analytically; the preset has no formula to show");
        }
    } else if (std::holds_alternative<DrawnFieldDef>(field)) {
        m_problem = tr("finite differences: a drawn field has no formula");
    }
    showSymbolic();
    rebuildPoints();
}

void JacobianView::showSymbolic()
{
    if (m_entries.empty() || m_entries.size() != m_variables.size() * m_variables.size()) {
        m_symbolic->setText(m_problem);
        return;
    }
    std::vector<QString> cells;
    for (const std::string &e : m_entries)
        cells.push_back(QString::fromStdString(e));
    QString text = cellsOf(m_variables, cells, QStringLiteral("0"));
    if (m_fromPreset)
        text += QStringLiteral("<br><small>%1</small>").arg(tr("from the preset's formula").toHtmlEscaped());
    m_symbolic->setText(text);
}

void JacobianView::setSeeds(const std::vector<std::vector<double>> &seeds)
{
    m_seeds = seeds;
    rebuildPoints();
}

void JacobianView::setEquilibria(const std::vector<Equilibrium> &equilibria)
{
    m_equilibria.clear();
    for (const Equilibrium &e : equilibria)
        m_equilibria.push_back(e.x);
    rebuildPoints();
}

void JacobianView::selectSeed(int seed)
{
    if (seed >= 0 && seed < int(m_seeds.size()))
        m_point->setCurrentIndex(seed);
}

void JacobianView::selectEquilibrium(int equilibrium)
{
    if (equilibrium >= 0 && equilibrium < int(m_equilibria.size()))
        m_point->setCurrentIndex(int(m_seeds.size()) + equilibrium);
}

void JacobianView::selectPoint(int index) { m_point->setCurrentIndex(index); }

void JacobianView::rebuildPoints()
{
    const int n = m_system ? m_system->dimension() : 0;
    auto coordinates = [](const auto &x) {
        QStringList parts;
        for (Eigen::Index i = 0; i < Eigen::Index(x.size()) && i < 4; ++i)
            parts << number(x[std::size_t(i)]);
        if (x.size() > 4)
            parts << QStringLiteral("…");
        return parts.join(QStringLiteral(", "));
    };
    const int previous = m_point->currentIndex();
    {
        const QSignalBlocker block(m_point);
        m_point->clear();
        for (std::size_t j = 0; j < m_seeds.size(); ++j)
            m_point->addItem(tr("Seed %1 (%2)").arg(j + 1).arg(coordinates(m_seeds[j])));
        for (const Vector &x : m_equilibria)
            m_point->addItem(tr("Equilibrium (%1)").arg(coordinates(std::vector<double>(x.data(), x.data() + x.size()))));
        m_point->setCurrentIndex(previous >= 0 && previous < m_point->count() ? previous : (m_point->count() > 0 ? 0 : -1));
    }
    m_point->setEnabled(n > 0 && m_point->count() > 0);
    evaluatePoint();
}

void JacobianView::evaluatePoint()
{
    m_numeric.clear();
    m_eigenvalues.clear();
    m_trace = m_determinant = std::nan("");
    m_numbersLabel->clear();
    const int index = m_point->currentIndex();
    const int n = m_system ? m_system->dimension() : 0;
    Vector x;
    if (index >= 0 && index < int(m_seeds.size()))
        x = Eigen::Map<const Vector>(m_seeds[std::size_t(index)].data(), Eigen::Index(m_seeds[std::size_t(index)].size()));
    else if (index >= int(m_seeds.size()) && index < int(m_seeds.size() + m_equilibria.size()))
        x = m_equilibria[std::size_t(index) - m_seeds.size()];
    if (n == 0 || n > kMaxEvaluated || x.size() != n) {
        m_summary->setText(n > 0 ? tr("Add a seed or show the equilibria to evaluate J at a point.") : QString());
        return;
    }
    // The Evaluator's J: the analytic or symbolic one, else its forward differences — the matrix
    // the analysis classifies equilibria by.
    Matrix J(n, n);
    RunStats stats;
    Evaluator(*m_system, stats).jacobian(m_t, x, J);
    std::vector<QString> cells;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            m_numeric.push_back(J(i, j));
            cells.push_back(number(J(i, j)));
        }
    m_numbersLabel->setText(cellsOf(m_variables, cells, QStringLiteral("0")));
    m_trace = J.trace();
    m_determinant = J.determinant();
    QStringList lambdas;
    if (J.allFinite()) {
        const Eigen::EigenSolver<Matrix> solver(J, false);
        const Eigen::VectorXcd values = solver.eigenvalues();
        double scale = 0;
        for (Eigen::Index k = 0; k < values.size(); ++k)
            scale = std::max(scale, std::abs(values[k]));
        const double tiny = 1e-12 * std::max(1.0, scale);
        for (Eigen::Index k = 0; k < values.size(); ++k) {
            const std::complex<double> v = values[k];
            m_eigenvalues.push_back(v);
            if (std::abs(v.imag()) <= tiny)
                lambdas << number(v.real());
            else if (v.imag() > 0) // its conjugate follows: one "a ± bi" for the pair
                lambdas << QStringLiteral("%1 ± %2i").arg(number(v.real()), number(v.imag()));
        }
    }
    m_summary->setText(tr("tr J = %1, det J = %2, λ = %3")
                           .arg(number(m_trace), number(m_determinant),
                                lambdas.isEmpty() ? tr("not finite") : lambdas.join(QStringLiteral(", "))));
}

} // namespace fieldlab

#include "widgets/scene_panel.h"

#include "fieldlab/presets.h"
#include "render/gallery_text.h"
#include "widgets/view_range_editor.h"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace fieldlab {

ScenePanel::ScenePanel(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    m_gallery = new QListWidget(this);
    m_gallery->setIconSize(QSize(120, 75));
    // Titles wrap beside their thumbnails instead of running off the dock (French ones are longer).
    m_gallery->setWordWrap(true);
    m_gallery->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_gallery->setResizeMode(QListView::Adjust);
    m_gallery->setMinimumHeight(220);
    m_gallery->setAccessibleName(tr("Gallery"));
    layout->addWidget(new QLabel(tr("<b>Gallery</b>")));
    layout->addWidget(m_gallery, 2);
    m_description = new QLabel(this);
    m_description->setWordWrap(true);
    layout->addWidget(m_description);

    m_expressionBox = new QGroupBox(tr("Field"), this);
    m_expressionLayout = new QVBoxLayout(m_expressionBox);
    m_error = new QLabel(this);
    m_error->setStyleSheet(QStringLiteral("color: #b22a00"));
    m_error->setWordWrap(true);
    layout->addWidget(m_expressionBox);
    m_parameterBox = new QGroupBox(tr("Parameters"), this);
    m_parameterLayout = new QFormLayout(m_parameterBox);
    layout->addWidget(m_parameterBox);
    auto *viewBox = new QGroupBox(tr("View"), this);
    auto *viewLayout = new QVBoxLayout(viewBox);
    m_view = new ViewRangeEditor(viewBox);
    viewLayout->addWidget(m_view);
    layout->addWidget(viewBox);
    layout->addStretch(1);
    connect(m_view, &ViewRangeEditor::viewEdited, this, &ScenePanel::viewEdited);

    connect(m_gallery, &QListWidget::itemActivated, this,
            [this](QListWidgetItem *item) { emit galleryActivated(item->data(Qt::UserRole).toString()); });
    connect(m_gallery, &QListWidget::itemClicked, this,
            [this](QListWidgetItem *item) { emit galleryActivated(item->data(Qt::UserRole).toString()); });
}

void ScenePanel::setGallery(const QStringList &titles, const QStringList &paths, const QList<QPixmap> &thumbnails)
{
    m_gallery->clear();
    for (int i = 0; i < titles.size(); ++i) {
        auto *item = new QListWidgetItem(thumbnails.value(i), titles[i], m_gallery);
        item->setData(Qt::UserRole, paths[i]);
        item->setToolTip(titles[i]);
    }
}

QLineEdit *ScenePanel::componentEditor(int i) const
{
    return i >= 0 && i < int(m_components.size()) ? m_components[std::size_t(i)] : nullptr;
}

QString ScenePanel::fieldError() const { return m_error->text(); }

void ScenePanel::showView(const ViewDef &view, const QStringList &variables) { m_view->showView(view, variables); }

void ScenePanel::showScene(const Scene &scene)
{
    m_field = scene.field;
    m_description->setText(galleryText(scene.description));
    // Expressions: one line per component.
    while (QLayoutItem *item = m_expressionLayout->takeAt(0)) {
        if (item->widget() != nullptr && item->widget() != m_error)
            item->widget()->deleteLater();
        delete item;
    }
    m_components.clear();
    if (const auto *expression = std::get_if<ExpressionDef>(&scene.field)) {
        for (std::size_t i = 0; i < expression->rhs.size(); ++i) {
            auto *edit = new QLineEdit(QString::fromStdString(expression->rhs[i]), m_expressionBox);
            edit->setPlaceholderText(QStringLiteral("d%1/dt").arg(QString::fromStdString(expression->variables[i])));
            edit->setToolTip(QStringLiteral("d%1/dt").arg(QString::fromStdString(expression->variables[i])));
            m_expressionLayout->addWidget(new QLabel(QStringLiteral("d%1/dt =").arg(QString::fromStdString(expression->variables[i]))));
            m_expressionLayout->addWidget(edit);
            connect(edit, &QLineEdit::textEdited, this, &ScenePanel::tryExpressions);
            m_components.push_back(edit);
        }
    } else if (const auto *preset = std::get_if<PresetFieldDef>(&scene.field)) {
        const PresetInfo *info = findPreset(preset->name);
        auto *label = new QLabel(QStringLiteral("<b>%1</b>: %2").arg(
            QString::fromStdString(preset->name),
            info ? QCoreApplication::translate("Presets", info->description.c_str()) : QString()));
        label->setWordWrap(true); // a long description must not widen the dock
        m_expressionLayout->addWidget(label);
    } else if (std::holds_alternative<DrawnFieldDef>(scene.field)) {
        m_expressionLayout->addWidget(new QLabel(tr("A field drawn by hand: paint strokes in the Draw mode.")));
    } else {
        m_expressionLayout->addWidget(new QLabel(tr("Particles and the effects the scene names.")));
    }
    m_error->clear();
    m_expressionLayout->addWidget(m_error);
    rebuildParameters(scene);
}

void ScenePanel::tryExpressions()
{
    auto *expression = std::get_if<ExpressionDef>(&m_field);
    if (expression == nullptr)
        return;
    ExpressionDef candidate = *expression;
    for (std::size_t i = 0; i < m_components.size(); ++i)
        candidate.rhs[i] = m_components[i]->text().toStdString();
    for (QLineEdit *edit : m_components)
        edit->setStyleSheet(QString());
    try {
        ExpressionSystem check(candidate);
        m_error->clear();
        *expression = candidate;
        emit fieldEdited(m_field);
    } catch (const ExpressionError &e) {
        // The previous field stays in use; the message sits under the offending line.
        const QString reason = QString::fromStdString(e.reason());
        const QString variable = e.component() >= 0 ? QString::fromStdString(candidate.variables[std::size_t(e.component())]) : QString();
        if (e.component() >= 0 && e.position() >= 0)
            m_error->setText(tr("d%1/dt: %2 at %3").arg(variable, reason).arg(e.position()));
        else if (e.component() >= 0)
            m_error->setText(tr("d%1/dt: %2").arg(variable, reason));
        else if (e.position() >= 0)
            m_error->setText(tr("%1 at %2").arg(reason).arg(e.position()));
        else
            m_error->setText(reason);
        if (e.component() >= 0 && e.component() < int(m_components.size())) {
            m_components[std::size_t(e.component())]->setStyleSheet(QStringLiteral("background-color: #fde0dc"));
            m_expressionLayout->removeWidget(m_error);
            const int index = m_expressionLayout->indexOf(m_components[std::size_t(e.component())]);
            m_expressionLayout->insertWidget(index + 1, m_error);
        }
    }
}

void ScenePanel::rebuildParameters(const Scene &scene)
{
    while (m_parameterLayout->rowCount() > 0)
        m_parameterLayout->removeRow(0);
    std::map<std::string, double> values;
    if (const auto *preset = std::get_if<PresetFieldDef>(&scene.field)) {
        if (const PresetInfo *info = findPreset(preset->name))
            for (const ParameterInfo &p : info->parameters)
                values[p.name] = preset->parameters.count(p.name) ? preset->parameters.at(p.name) : p.value;
    } else if (const auto *expression = std::get_if<ExpressionDef>(&scene.field)) {
        values = expression->parameters;
    }
    m_parameterBox->setVisible(!values.empty());
    for (const auto &[name, value] : values) {
        auto *spin = new QDoubleSpinBox(m_parameterBox);
        const double span = std::max(1.0, std::abs(value) * 4);
        spin->setRange(-span * 10, span * 10);
        spin->setDecimals(std::abs(value) < 0.01 && value != 0 ? 8 : 4);
        spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
        spin->setValue(value);
        spin->setKeyboardTracking(false);
        auto *slider = new QSlider(Qt::Horizontal, m_parameterBox);
        slider->setRange(0, 1000);
        const double lo = value >= 0 ? 0.0 : -span, hi = value >= 0 ? span : span;
        auto toSlider = [lo, hi](double v) { return int(std::round((v - lo) / (hi - lo) * 1000)); };
        slider->setValue(toSlider(value));
        auto *row = new QWidget(m_parameterBox);
        auto *rowLayout = new QHBoxLayout(row);
        rowLayout->setContentsMargins(0, 0, 0, 0);
        rowLayout->addWidget(slider, 1);
        rowLayout->addWidget(spin);
        m_parameterLayout->addRow(QString::fromStdString(name), row);
        connect(slider, &QSlider::sliderMoved, spin, [spin, lo, hi](int position) { spin->setValue(lo + (hi - lo) * position / 1000.0); });
        const std::string key = name;
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, key](double v) {
            if (auto *preset = std::get_if<PresetFieldDef>(&m_field))
                preset->parameters[key] = v;
            else if (auto *expression = std::get_if<ExpressionDef>(&m_field))
                expression->parameters[key] = v;
            emit fieldEdited(m_field);
        });
    }
}

} // namespace fieldlab

#include "widgets/scene_panel.h"

#include "fieldlab/expression_system.h"
#include "fieldlab/presets.h"
#include "render/gallery_text.h"
#include "widgets/jacobian_view.h"
#include "widgets/number_edit.h"
#include "widgets/view_range_editor.h"

#include <QCoreApplication>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTimer>
#include <QToolButton>
#include <QListWidget>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>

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
    buildHeader(layout);

    m_expressionBox = new QGroupBox(tr("Field"), this);
    m_expressionLayout = new QVBoxLayout(m_expressionBox);
    m_error = new QLabel(this);
    m_error->setStyleSheet(QStringLiteral("color: #b22a00"));
    m_error->setWordWrap(true);
    layout->addWidget(m_expressionBox);
    m_parameterBox = new QGroupBox(tr("Parameters"), this);
    m_parameterLayout = new QFormLayout(m_parameterBox);
    layout->addWidget(m_parameterBox);
    // Adding a parameter (typed fields): its name, then the button.
    m_newParameter = new QWidget(this);
    auto *newRow = new QHBoxLayout(m_newParameter);
    newRow->setContentsMargins(0, 0, 0, 0);
    m_newParameterName = new QLineEdit(m_newParameter);
    m_newParameterName->setObjectName(QStringLiteral("new-parameter-name"));
    m_newParameterName->setPlaceholderText(tr("name"));
    auto *addParameter = new QPushButton(tr("Add Parameter"), m_newParameter);
    addParameter->setObjectName(QStringLiteral("add-parameter"));
    newRow->addWidget(m_newParameterName, 1);
    newRow->addWidget(addParameter);
    layout->addWidget(m_newParameter);
    auto requestParameter = [this] {
        const QString name = m_newParameterName->text().trimmed();
        if (name.isEmpty()) {
            showFieldError(tr("A new parameter needs a name"));
            return;
        }
        emit parameterAddRequested(name, 1.0);
    };
    connect(addParameter, &QPushButton::clicked, this, requestParameter);
    connect(m_newParameterName, &QLineEdit::returnPressed, this, requestParameter);
    m_jacobian = new JacobianView(this);
    layout->addWidget(m_jacobian);
    auto *viewBox = new QGroupBox(tr("View"), this);
    auto *viewLayout = new QVBoxLayout(viewBox);
    m_view = new ViewRangeEditor(viewBox);
    viewLayout->addWidget(m_view);
    layout->addWidget(viewBox);
    layout->addStretch(1);
    connect(m_view, &ViewRangeEditor::viewEdited, this, &ScenePanel::viewEdited);
    // A typed expression is tried once the typing pauses: the texts in between ("sin(", "x*") are
    // no field and must not flash errors or restart the runs.
    m_typingPause = new QTimer(this);
    m_typingPause->setSingleShot(true);
    m_typingPause->setInterval(kTypingPauseMs);
    connect(m_typingPause, &QTimer::timeout, this, &ScenePanel::commitExpressions);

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

QLineEdit *ScenePanel::variableNameEditor(int i) const
{
    return i >= 0 && i < int(m_variableNames.size()) ? m_variableNames[std::size_t(i)] : nullptr;
}

QString ScenePanel::fieldError() const { return m_error->text(); }

void ScenePanel::showView(const ViewDef &view, const QStringList &variables) { m_view->showView(view, variables); }

void ScenePanel::buildHeader(QVBoxLayout *layout)
{
    m_header = new QGroupBox(tr("Scene"), this);
    auto *form = new QFormLayout(m_header);
    m_title = new QLineEdit(m_header);
    m_title->setObjectName(QStringLiteral("scene-title"));
    m_descriptionEdit = new QPlainTextEdit(m_header);
    m_descriptionEdit->setObjectName(QStringLiteral("scene-description"));
    m_descriptionEdit->setTabChangesFocus(true);
    m_descriptionEdit->setMaximumHeight(80);
    auto timeEdit = [this](const char *name) {
        auto *box = new NumberEdit(m_header);
        box->setObjectName(QLatin1String(name));
        return box;
    };
    m_t0 = timeEdit("time-start");
    m_t1 = timeEdit("time-end");
    m_t1->setToolTip(tr("Every run ends at t1"));
    form->addRow(tr("Title"), m_title);
    form->addRow(tr("Description"), m_descriptionEdit);
    form->addRow(tr("t0"), m_t0);
    form->addRow(tr("t1"), m_t1);
    layout->addWidget(m_header);
    connect(m_title, &QLineEdit::textEdited, this, &ScenePanel::titleEdited);
    connect(m_descriptionEdit, &QPlainTextEdit::textChanged, this,
            [this] { emit descriptionEdited(m_descriptionEdit->toPlainText()); });
    // The other end stays as the scene has it; the document refuses a span that does not run forward.
    connect(m_t0, &NumberEdit::valueEdited, this, [this](double t0) { emit timeSpanEdited(t0, m_span.second); });
    connect(m_t1, &NumberEdit::valueEdited, this, [this](double t1) { emit timeSpanEdited(m_span.first, t1); });
    connect(m_t0, &NumberEdit::entryRefused, this,
            [this](const QString &typed) { showFieldError(tr("t0: '%1' is not a number").arg(typed)); });
    connect(m_t1, &NumberEdit::entryRefused, this,
            [this](const QString &typed) { showFieldError(tr("t1: '%1' is not a number").arg(typed)); });
}

void ScenePanel::showHeader(const Scene &scene)
{
    const bool typed = std::holds_alternative<ExpressionDef>(scene.field);
    m_header->setVisible(typed);
    m_description->setVisible(!typed);
    m_newParameter->setVisible(typed);
    if (!typed)
        return;
    const QSignalBlocker blockTitle(m_title), blockDescription(m_descriptionEdit);
    // A lesson's texts as the gallery shows them (in the user's language); what is typed is the user's.
    if (m_title->text() != galleryText(scene.title))
        m_title->setText(galleryText(scene.title));
    if (m_descriptionEdit->toPlainText() != galleryText(scene.description))
        m_descriptionEdit->setPlainText(galleryText(scene.description));
    m_span = {scene.time.t0, scene.time.t1};
    m_t0->setValue(scene.time.t0);
    m_t1->setValue(scene.time.t1);
}

void ScenePanel::showScene(const Scene &scene)
{
    m_field = scene.field;
    m_pending = false;
    m_typingPause->stop();
    m_description->setText(galleryText(scene.description));
    showHeader(scene);
    // Expressions: one line per component.
    while (QLayoutItem *item = m_expressionLayout->takeAt(0)) {
        if (item->widget() != nullptr && item->widget() != m_error) {
            // Out of the panel at once (findChild, focus), deleted once its signal has returned.
            item->widget()->hide();
            item->widget()->setParent(nullptr);
            item->widget()->deleteLater();
        }
        delete item;
    }
    m_components.clear();
    m_variableNames.clear();
    if (const auto *expression = std::get_if<ExpressionDef>(&scene.field)) {
        showExpressions(*expression);
    } else if (const auto *preset = std::get_if<PresetFieldDef>(&scene.field)) {
        const PresetInfo *info = findPreset(preset->name);
        auto *label = new QLabel(QStringLiteral("<b>%1</b>: %2").arg(
            QString::fromStdString(preset->name),
            info ? QCoreApplication::translate("Presets", info->description.c_str()) : QString()));
        label->setWordWrap(true); // a long description must not widen the dock
        m_expressionLayout->addWidget(label);
        auto *type = new QPushButton(tr("Type This Field"), m_expressionBox);
        type->setObjectName(QStringLiteral("type-field"));
        const bool hasFormula = info != nullptr && !info->formula.empty();
        type->setEnabled(hasFormula);
        type->setToolTip(hasFormula ? tr("Replace the preset by its formula as expressions you can edit")
                                    : tr("This preset has no formula to type"));
        m_expressionLayout->addWidget(type);
        connect(type, &QPushButton::clicked, this, &ScenePanel::typeFieldRequested);
    } else if (std::holds_alternative<DrawnFieldDef>(scene.field)) {
        m_expressionLayout->addWidget(new QLabel(tr("A field drawn by hand: paint strokes in the Draw mode.")));
    } else {
        m_expressionLayout->addWidget(new QLabel(tr("Particles and the effects the scene names.")));
    }
    m_error->clear();
    m_expressionLayout->addWidget(m_error);
    rebuildParameters(scene);
}

QWidget *ScenePanel::variableHeading(std::size_t i, const QString &variable, bool removable)
{
    auto *heading = new QWidget(m_expressionBox);
    auto *row = new QHBoxLayout(heading);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(1);
    // d[name]/dt =: the name is a box of its own, renamed at Enter in every formula that uses it.
    auto *name = new QLineEdit(variable, heading);
    name->setObjectName(QStringLiteral("variable-name-%1").arg(i));
    name->setToolTip(tr("The name of the variable: Enter renames it in every formula"));
    name->setMaximumWidth(name->fontMetrics().horizontalAdvance(QStringLiteral("MMMMMMMM")));
    row->addWidget(new QLabel(QStringLiteral("d"), heading));
    row->addWidget(name);
    row->addWidget(new QLabel(QStringLiteral("/dt ="), heading), 1);
    const int component = int(i);
    connect(name, &QLineEdit::editingFinished, this, [this, component, name, variable] {
        const QString typed = name->text().trimmed();
        if (typed == variable)
            return;
        // Queued: the answer rebuilds these rows, the box among them. Typing pending in a line is
        // applied first, so that the rename sees it.
        QMetaObject::invokeMethod(this, [this, component, typed] {
            if (m_pending)
                commitExpressions();
            emit variableRenameRequested(component, typed);
        }, Qt::QueuedConnection);
    });
    m_variableNames.push_back(name);
    if (removable) {
        auto *remove = new QToolButton(heading);
        remove->setText(QStringLiteral("−"));
        remove->setObjectName(QStringLiteral("remove-variable-%1").arg(i));
        remove->setToolTip(tr("Remove the variable %1").arg(variable));
        row->addWidget(remove);
        // Queued: the answer rebuilds these rows, the button among them.
        connect(remove, &QToolButton::clicked, this, [this, component] { emit variableRemoveRequested(component); },
                Qt::QueuedConnection);
    }
    return heading;
}

void ScenePanel::showExpressions(const ExpressionDef &expression)
{
    const bool removable = expression.rhs.size() > 2; // the plane is the least the canvas draws
    for (std::size_t i = 0; i < expression.rhs.size(); ++i) {
        const QString variable = QString::fromStdString(expression.variables[i]);
        auto *edit = new QLineEdit(QString::fromStdString(expression.rhs[i]), m_expressionBox);
        edit->setPlaceholderText(QStringLiteral("d%1/dt").arg(variable));
        edit->setToolTip(QStringLiteral("d%1/dt").arg(variable));
        QWidget *heading = variableHeading(i, variable, removable);
        m_expressionLayout->addWidget(heading);
        m_expressionLayout->addWidget(edit);
        connect(edit, &QLineEdit::textEdited, this, [this] {
            m_pending = true;
            m_typingPause->start(kTypingPauseMs); // restarted at every key
        });
        // Enter applies it at once; leaving the line, as soon as the event loop is back (not inside
        // the focus change: the window may be closing) unless typing resumes in another line.
        connect(edit, &QLineEdit::returnPressed, this, &ScenePanel::commitExpressions);
        connect(edit, &QLineEdit::editingFinished, this, [this] {
            if (m_pending)
                m_typingPause->start(0);
        });
        m_components.push_back(edit);
    }
    if (expression.rhs.size() < kMaxExpressionComponents) {
        auto *add = new QPushButton(tr("Add Variable"), m_expressionBox);
        add->setObjectName(QStringLiteral("add-variable"));
        add->setToolTip(tr("One more state component, with its own dX/dt line (0 until typed)"));
        m_expressionLayout->addWidget(add);
        connect(add, &QPushButton::clicked, this, &ScenePanel::variableAddRequested, Qt::QueuedConnection);
    }
}

void ScenePanel::showFieldError(const QString &message)
{
    m_error->setText(message);
}

void ScenePanel::commitExpressions()
{
    m_typingPause->stop();
    m_pending = false;
    auto *expression = std::get_if<ExpressionDef>(&m_field);
    if (expression == nullptr || m_components.size() != expression->rhs.size())
        return;
    ExpressionDef candidate = *expression;
    for (std::size_t i = 0; i < m_components.size(); ++i)
        candidate.rhs[i] = m_components[i]->text().toStdString();
    for (QLineEdit *edit : m_components)
        edit->setStyleSheet(QString());
    try {
        ExpressionSystem check(candidate);
        m_error->clear();
        if (candidate.rhs == expression->rhs)
            return; // back to the field in use: nothing to apply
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

std::pair<double, double> ScenePanel::sliderRange(const std::string &name, double value) const
{
    if (const auto *expression = std::get_if<ExpressionDef>(&m_field))
        if (const auto it = expression->ranges.find(name); it != expression->ranges.end())
            return {it->second[0], it->second[1]};
    const double span = std::max(1.0, std::abs(value) * 4);
    return {value >= 0 ? 0.0 : -span, span};
}

void ScenePanel::rebuildParameters(const Scene &scene)
{
    // Out of the panel at once, deleted once the event loop is back: the edit being answered may
    // have come from one of these rows' own boxes, still inside its signal.
    while (m_parameterLayout->rowCount() > 0) {
        const QFormLayout::TakeRowResult row = m_parameterLayout->takeRow(0);
        for (QLayoutItem *item : {row.labelItem, row.fieldItem}) {
            if (item == nullptr)
                continue;
            if (QWidget *widget = item->widget()) {
                widget->hide();
                widget->setParent(nullptr);
                widget->deleteLater();
            }
            delete item;
        }
    }
    std::map<std::string, double> values;
    const bool typed = std::holds_alternative<ExpressionDef>(scene.field);
    if (const auto *preset = std::get_if<PresetFieldDef>(&scene.field)) {
        if (const PresetInfo *info = findPreset(preset->name))
            for (const ParameterInfo &p : info->parameters)
                values[p.name] = preset->parameters.count(p.name) ? preset->parameters.at(p.name) : p.value;
    } else if (const auto *expression = std::get_if<ExpressionDef>(&scene.field)) {
        values = expression->parameters;
    }
    m_parameterBox->setVisible(!values.empty());
    for (const auto &[name, value] : values)
        addParameterRow(name, value, typed);
}

void ScenePanel::addParameterRow(const std::string &key, double value, bool typed)
{
    const QString qname = QString::fromStdString(key);
    // The value as the scene holds it, whatever its magnitude (ε = 1e-9 is not 0.0000).
    auto *box = new NumberEdit(m_parameterBox);
    box->setObjectName(QStringLiteral("parameter-") + qname);
    box->setValue(value);
    const auto [lo, hi] = sliderRange(key, value);
    auto *slider = new QSlider(Qt::Horizontal, m_parameterBox);
    slider->setObjectName(QStringLiteral("parameter-slider-") + qname);
    slider->setRange(0, 1000);
    auto *row = new QWidget(m_parameterBox);
    auto *rows = new QVBoxLayout(row);
    rows->setContentsMargins(0, 0, 0, 0);
    auto *rowLayout = new QHBoxLayout;
    rowLayout->addWidget(slider, 1);
    rowLayout->addWidget(box);
    rows->addLayout(rowLayout);
    m_parameterLayout->addRow(qname, row);
    // The slider maps 0…1000 onto the range in use.
    auto position = [](double v, double a, double b) { return int(std::round((std::clamp(v, a, b) - a) / (b - a) * 1000)); };
    slider->setValue(position(value, lo, hi));
    auto apply = [this, key](double v) {
        if (auto *preset = std::get_if<PresetFieldDef>(&m_field))
            preset->parameters[key] = v;
        else if (auto *field = std::get_if<ExpressionDef>(&m_field))
            field->parameters[key] = v;
        emit fieldEdited(m_field);
    };
    connect(slider, &QSlider::sliderMoved, box, [this, key, box, apply](int at) {
        const auto [a, b] = sliderRange(key, box->value());
        const double v = a + (b - a) * at / 1000.0;
        box->setValue(v);
        apply(v);
    });
    connect(box, &NumberEdit::valueEdited, this, [this, key, qname, box, slider, position, apply](double v) {
        // A saved range bounds the value too (the file refuses a value outside it); the default
        // one follows the value.
        const auto *field = std::get_if<ExpressionDef>(&m_field);
        if (field != nullptr)
            if (const auto it = field->ranges.find(key); it != field->ranges.end() && !(v >= it->second[0] && v <= it->second[1])) {
                showFieldError(tr("%1 = %2 is outside its slider's range, %3 to %4")
                                   .arg(qname, NumberEdit::format(v), NumberEdit::format(it->second[0]),
                                        NumberEdit::format(it->second[1])));
                box->setValue(field->parameters.at(key));
                return;
            }
        const auto [a, b] = sliderRange(key, v);
        {
            const QSignalBlocker blockSlider(slider);
            slider->setValue(position(v, a, b));
        }
        apply(v);
    });
    auto notANumber = [this, qname](const QString &text) { showFieldError(tr("%1: '%2' is not a number").arg(qname, text)); };
    connect(box, &NumberEdit::entryRefused, this, notANumber);
    if (!typed)
        return;
    // A typed field's parameter: the slider's range, and a button to remove it.
    auto *rangeLayout = new QHBoxLayout;
    auto rangeBox = [row, qname](const QString &name, double v) {
        auto *end = new NumberEdit(row);
        end->setObjectName(name + qname);
        end->setValue(v);
        return end;
    };
    NumberEdit *from = rangeBox(QStringLiteral("parameter-min-"), lo);
    NumberEdit *to = rangeBox(QStringLiteral("parameter-max-"), hi);
    from->setToolTip(tr("The slider's left end"));
    to->setToolTip(tr("The slider's right end"));
    rangeLayout->addWidget(new QLabel(tr("slider from"), row));
    rangeLayout->addWidget(from, 1);
    rangeLayout->addWidget(new QLabel(tr("to"), row));
    rangeLayout->addWidget(to, 1);
    auto *remove = new QToolButton(row);
    remove->setText(QStringLiteral("−"));
    remove->setObjectName(QStringLiteral("remove-parameter-") + qname);
    remove->setToolTip(tr("Remove the parameter %1").arg(qname));
    rangeLayout->addWidget(remove);
    rows->addLayout(rangeLayout);
    // One end edited: the other is the range's own (saved, or the slider's). A refused range puts
    // both boxes back: they show what the scene holds.
    auto setRange = [this, key, qname, from, to, slider, box, position, lo, hi](bool fromEdited) {
        auto *field = std::get_if<ExpressionDef>(&m_field);
        if (field == nullptr)
            return;
        const auto saved = field->ranges.find(key);
        const double oldA = saved != field->ranges.end() ? saved->second[0] : lo;
        const double oldB = saved != field->ranges.end() ? saved->second[1] : hi;
        const double a = fromEdited ? from->value() : oldA, b = fromEdited ? oldB : to->value();
        if (!(a < b)) {
            showFieldError(tr("The slider of %1 needs from < to").arg(qname));
            from->setValue(oldA);
            to->setValue(oldB);
            return;
        }
        m_error->clear();
        // The range is the scene's: saved with it, one undo step (SceneDocument::editParameterRange).
        // The value moves into it if outside, in the same step, as the document does.
        double &v = field->parameters[key];
        v = std::clamp(v, a, b);
        field->ranges[key] = {a, b};
        box->setValue(v);
        {
            const QSignalBlocker blockSlider(slider);
            slider->setValue(position(v, a, b));
        }
        emit parameterRangeEdited(qname, a, b);
    };
    connect(from, &NumberEdit::valueEdited, this, [setRange] { setRange(true); });
    connect(to, &NumberEdit::valueEdited, this, [setRange] { setRange(false); });
    connect(from, &NumberEdit::entryRefused, this, notANumber);
    connect(to, &NumberEdit::entryRefused, this, notANumber);
    connect(remove, &QToolButton::clicked, this, [this, qname] { emit parameterRemoveRequested(qname); },
            Qt::QueuedConnection);
}

void ScenePanel::highlightLesson(const QString &path)
{
    for (int row = 0; row < m_gallery->count(); ++row)
        if (!path.isEmpty() && m_gallery->item(row)->data(Qt::UserRole).toString() == path) {
            m_gallery->setCurrentRow(row);
            m_gallery->scrollToItem(m_gallery->item(row));
            return;
        }
    m_gallery->setCurrentRow(-1);
    m_gallery->clearSelection();
}

} // namespace fieldlab

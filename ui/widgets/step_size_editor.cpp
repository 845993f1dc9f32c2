#include "widgets/step_size_editor.h"

#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

const int kNotches = int(std::lround(StepSizeEditor::kNotchesPerDecade *
                                     std::log10(StepSizeEditor::kMaximum / StepSizeEditor::kMinimum)));

bool parseNumber(const QString &text, double &value)
{
    bool ok = false;
    value = text.trimmed().toDouble(&ok);
    return ok && std::isfinite(value);
}

} // namespace

StepSizeEditor::StepSizeEditor(QWidget *parent) : QWidget(parent)
{
    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setRange(0, kNotches);
    m_slider->setPageStep(kNotchesPerDecade / 2);
    m_slider->setMinimumWidth(90);
    m_slider->setToolTip(tr("h on a logarithmic scale: one decade per %1 notches").arg(kNotchesPerDecade));
    m_entry = new QLineEdit(this);
    m_entry->setMinimumWidth(80);
    m_entry->setToolTip(tr("h exactly: a number (0.01, 2.5e-3) or a quotient (1/60)"));
    m_entry->setAccessibleName(tr("Step size h"));
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(2, 0, 2, 0);
    layout->setSpacing(4);
    layout->addWidget(m_slider, 1);
    layout->addWidget(m_entry);
    showValue();
    connect(m_slider, &QSlider::valueChanged, this, [this](int notch) {
        // The notch's value, rounded to three significant digits: the slider picks round numbers.
        const double h = QString::number(valueOfNotch(notch), 'g', 3).toDouble();
        if (notchOf(m_value) != notch)
            setValue(h);
    });
    connect(m_entry, &QLineEdit::editingFinished, this, &StepSizeEditor::takeEntry);
}

bool StepSizeEditor::parse(const QString &text, double &h)
{
    const qsizetype slash = text.indexOf(QLatin1Char('/'));
    double value = 0;
    if (slash < 0) {
        if (!parseNumber(text, value))
            return false;
    } else {
        double a = 0, b = 0;
        if (!parseNumber(text.left(slash), a) || !parseNumber(text.mid(slash + 1), b) || b == 0)
            return false;
        value = a / b;
    }
    if (!(value > 0) || !std::isfinite(value))
        return false;
    h = value;
    return true;
}

int StepSizeEditor::notchOf(double h)
{
    if (!(h > 0))
        return 0;
    return std::clamp(int(std::lround(kNotchesPerDecade * std::log10(h / kMinimum))), 0, kNotches);
}

double StepSizeEditor::valueOfNotch(int notch) { return kMinimum * std::pow(10.0, double(notch) / kNotchesPerDecade); }

void StepSizeEditor::setValue(double h)
{
    if (!(h > 0) || !std::isfinite(h) || h == m_value) {
        showValue();
        return;
    }
    m_value = h;
    showValue();
    emit valueChanged(m_value);
}

void StepSizeEditor::showValue()
{
    const QSignalBlocker block(m_slider);
    m_slider->setValue(notchOf(m_value));
    // What was typed stays as typed ("1/60"); otherwise the shortest text that reads back to h.
    double typed = 0;
    QString text = m_typed;
    if (!parse(text, typed) || typed != m_value) {
        text = QString::number(m_value, 'g', 6);
        if (text.toDouble() != m_value)
            text = QString::number(m_value, 'g', 17);
    }
    m_entry->setText(text);
    m_entry->setStyleSheet(QString());
    m_entry->setProperty("invalid", false);
}

void StepSizeEditor::takeEntry()
{
    double h = 0;
    if (!parse(m_entry->text(), h)) {
        // A bad entry keeps the previous h and says so where it was typed.
        m_entry->setStyleSheet(QStringLiteral("background-color: #fde0dc"));
        m_entry->setProperty("invalid", true);
        m_entry->setToolTip(tr("'%1' is not a step size: type a positive number or a quotient such as 1/60")
                                .arg(m_entry->text()));
        return;
    }
    m_entry->setToolTip(tr("h exactly: a number (0.01, 2.5e-3) or a quotient (1/60)"));
    m_typed = m_entry->text().trimmed();
    setValue(h);
}

} // namespace fieldlab

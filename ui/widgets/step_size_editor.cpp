#include "widgets/step_size_editor.h"

#include "widgets/number_edit.h"

#include <QHBoxLayout>
#include <QLineEdit>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

int notchCount(double minimum, double maximum)
{
    return int(std::lround(StepSizeEditor::kNotchesPerDecade * std::log10(maximum / minimum)));
}

QStyleOptionSlider sliderOption(const QSlider &slider)
{
    QStyleOptionSlider option;
    option.initFrom(&slider);
    option.subControls = QStyle::SC_None;
    option.orientation = slider.orientation();
    option.minimum = slider.minimum();
    option.maximum = slider.maximum();
    option.sliderPosition = option.sliderValue = slider.value();
    return option;
}

/// A slider whose handle, dragged, moves a fixed number of notches per pixel whatever the
/// slider's width: the table keeps it short and a drag still moves h by one decade per
/// kPixelsPerDecade. A press off the handle pages as QSlider does.
class DecadeSlider : public QSlider {
public:
    DecadeSlider(double pixelsPerDecade, QWidget *parent)
        : QSlider(Qt::Horizontal, parent), m_notchesPerPixel(StepSizeEditor::kNotchesPerDecade / pixelsPerDecade)
    {
    }

    double pixelsPerDecade() const { return StepSizeEditor::kNotchesPerDecade / m_notchesPerPixel; }

protected:
    void mousePressEvent(QMouseEvent *event) override
    {
        const QStyleOptionSlider option = sliderOption(*this);
        const QRect handle = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
        if (event->button() != Qt::LeftButton || !handle.contains(event->position().toPoint())) {
            QSlider::mousePressEvent(event);
            return;
        }
        m_dragging = true;
        m_pressX = event->position().x();
        m_pressValue = value();
        setSliderDown(true);
        event->accept();
    }

    void mouseMoveEvent(QMouseEvent *event) override
    {
        if (!m_dragging) {
            QSlider::mouseMoveEvent(event);
            return;
        }
        const double notches = (event->position().x() - m_pressX) * m_notchesPerPixel;
        setSliderPosition(std::clamp(m_pressValue + int(std::lround(notches)), minimum(), maximum()));
        event->accept();
    }

    void mouseReleaseEvent(QMouseEvent *event) override
    {
        if (!m_dragging) {
            QSlider::mouseReleaseEvent(event);
            return;
        }
        m_dragging = false;
        setSliderDown(false);
        event->accept();
    }

private:
    double m_notchesPerPixel;
    bool m_dragging = false;
    double m_pressX = 0;
    int m_pressValue = 0;
};

/// The sliders' width in the table (px): short, since the drag's rate does not depend on it.
constexpr int kSliderWidth = 140;

} // namespace

StepSizeEditor::StepSizeEditor(Quantity quantity, QWidget *parent)
    : QWidget(parent), m_quantity(quantity), m_minimum(quantity == Quantity::StepSize ? kMinimum : kToleranceMinimum),
      m_maximum(quantity == Quantity::StepSize ? kMaximum : kToleranceMaximum), m_value(quantity == Quantity::StepSize ? 0.01 : 1e-6)
{
    const bool step = quantity == Quantity::StepSize;
    m_slider = new DecadeSlider(step ? kPixelsPerDecade : kTolerancePixelsPerDecade, this);
    m_slider->setRange(0, notchCount(m_minimum, m_maximum));
    m_slider->setPageStep(kNotchesPerDecade / 2);
    m_slider->setMinimumWidth(kSliderWidth);
    m_slider->setToolTip(step ? tr("h on a logarithmic scale: one decade per %1 notches").arg(kNotchesPerDecade)
                              : tr("Tolerance on a logarithmic scale: one decade per %1 notches").arg(kNotchesPerDecade));
    m_entry = new QLineEdit(this);
    m_entry->setMinimumWidth(80);
    m_entry->setAccessibleName(step ? tr("Step size h") : tr("Tolerance"));
    setHint(step ? tr("h exactly: a number (0.01, 2.5e-3) or a quotient (1/60)") : tr("Tolerance exactly: a number (1e-6, 0.001)"));
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(2, 0, 2, 0);
    layout->setSpacing(4);
    layout->addWidget(m_slider, 1);
    layout->addWidget(m_entry);
    showValue();
    connect(m_slider, &QSlider::valueChanged, this, [this](int notch) {
        // The notch's value, rounded to three significant digits: the slider picks round numbers.
        const double h = QString::number(valueOfNotch(notch, m_minimum), 'g', 3).toDouble();
        if (notchOf(m_value, m_minimum, m_maximum) != notch)
            setValue(h);
    });
    connect(m_entry, &QLineEdit::editingFinished, this, &StepSizeEditor::takeEntry);
}

void StepSizeEditor::setHint(const QString &hint)
{
    m_hint = hint;
    m_entry->setToolTip(hint);
}

bool StepSizeEditor::parse(const QString &text, double &h)
{
    const qsizetype slash = text.indexOf(QLatin1Char('/'));
    double value = 0;
    if (slash < 0) {
        if (!NumberEdit::parse(text, value))
            return false;
    } else {
        double a = 0, b = 0;
        if (!NumberEdit::parse(text.left(slash), a) || !NumberEdit::parse(text.mid(slash + 1), b) || b == 0)
            return false;
        value = a / b;
    }
    if (!(value > 0) || !std::isfinite(value))
        return false;
    h = value;
    return true;
}

QString StepSizeEditor::text(double h)
{
    const QString decimal = QString::number(h, 'g', 6);
    if (decimal.toDouble() == h)
        return decimal;
    // 1/60 is 0.016666666666666666: a student reads the quotient, the run uses the same double.
    if (h > 0 && 1 / h <= kLargestDenominator + 0.5) {
        const long n = std::lround(1 / h);
        if (n >= 2 && 1.0 / double(n) == h)
            return QStringLiteral("1/%1").arg(n);
    }
    return QString::number(h, 'g', QLocale::FloatingPointShortest);
}

int StepSizeEditor::notchOf(double h, double minimum, double maximum)
{
    if (!(h > 0))
        return 0;
    return std::clamp(int(std::lround(kNotchesPerDecade * std::log10(h / minimum))), 0, notchCount(minimum, maximum));
}

double StepSizeEditor::valueOfNotch(int notch, double minimum)
{
    return minimum * std::pow(10.0, double(notch) / kNotchesPerDecade);
}

double StepSizeEditor::pixelsPerDecade() const { return static_cast<const DecadeSlider *>(m_slider)->pixelsPerDecade(); }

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
    m_slider->setValue(notchOf(m_value, m_minimum, m_maximum));
    // What was typed stays as typed ("2/120"); otherwise the text that reads back to h.
    double typed = 0;
    const QString text = parse(m_typed, typed) && typed == m_value ? m_typed : StepSizeEditor::text(m_value);
    m_entry->setText(text);
    m_entry->setCursorPosition(0); // a long text shows its start, not its last digits
    m_entry->setStyleSheet(QString());
    m_entry->setProperty("invalid", false);
}

void StepSizeEditor::takeEntry()
{
    double h = 0;
    if (!parse(m_entry->text(), h)) {
        // A bad entry keeps the previous value and says so where it was typed.
        m_entry->setStyleSheet(QStringLiteral("background-color: #fde0dc"));
        m_entry->setProperty("invalid", true);
        m_entry->setToolTip(m_quantity == Quantity::StepSize
                                ? tr("'%1' is not a step size: type a positive number or a quotient such as 1/60").arg(m_entry->text())
                                : tr("'%1' is not a tolerance: type a positive number such as 1e-6").arg(m_entry->text()));
        return;
    }
    m_entry->setToolTip(m_hint);
    m_typed = m_entry->text().trimmed();
    setValue(h);
}

} // namespace fieldlab

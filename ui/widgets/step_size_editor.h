#pragma once
// A positive setting on a logarithmic scale: the step size h (a logarithmic slider to sweep it by
// ear, 24 notches a decade from 1e-5 to 10; its handle dragged 100 px moves ×10 whatever the
// slider's width, so that the table keeps it short) or an adaptive run's tolerance (1e-12 … 0.1), beside an exact entry ("0.01",
// "1/60", "2.5e-3") that keeps what was typed to the last bit and shows an h = 1/n as "1/n".

#include <QWidget>

class QLineEdit;
class QSlider;

namespace fieldlab {

class StepSizeEditor : public QWidget {
    Q_OBJECT

public:
    /// What the editor holds: its slider's range and width, its messages.
    enum class Quantity { StepSize, Tolerance };

    explicit StepSizeEditor(QWidget *parent = nullptr) : StepSizeEditor(Quantity::StepSize, parent) {}
    explicit StepSizeEditor(Quantity quantity, QWidget *parent = nullptr);

    static constexpr double kMinimum = 1e-5; ///< smallest h on the slider
    static constexpr double kMaximum = 10;   ///< largest h on the slider
    static constexpr double kToleranceMinimum = 1e-12; ///< smallest tolerance on the slider
    static constexpr double kToleranceMaximum = 0.1;   ///< largest tolerance on the slider
    static constexpr int kNotchesPerDecade = 24;
    /// The h slider's drag per decade (px): a drag of 100 px moves h ×10.
    static constexpr int kPixelsPerDecade = 100;
    /// The tolerance slider's (orders of magnitude matter there, 11 decades of them): 15 px.
    static constexpr int kTolerancePixelsPerDecade = 15;
    /// Largest n for which an h exactly equal (in double) to 1/n is shown as "1/n".
    static constexpr int kLargestDenominator = 10000;

    double value() const { return m_value; }
    /// Sets the value exactly (emits valueChanged when it differs); values outside the slider's
    /// range are kept as they are and pin the slider to its end.
    void setValue(double h);
    /// The entry's tooltip (also shown again once a bad entry is corrected).
    void setHint(const QString &hint);

    /// Parses an entry: a positive finite number or a quotient "a/b"; false for anything else.
    static bool parse(const QString &text, double &h);
    /// What the entry shows for h: six significant digits when they are exact ("0.01"), else
    /// "1/n" when h == 1.0/n exactly (n ≤ 10000), else the shortest decimal that reads back to h.
    static QString text(double h);
    /// The slider notch nearest to h: round(24 · log10(h / minimum)), clamped to the slider.
    static int notchOf(double h, double minimum = kMinimum, double maximum = kMaximum);
    /// The value at a notch: minimum · 10^(notch / 24).
    static double valueOfNotch(int notch, double minimum = kMinimum);

    /// How far the slider's handle is dragged for a decade (px), whatever the slider's width:
    /// kPixelsPerDecade for h, kTolerancePixelsPerDecade for a tolerance.
    double pixelsPerDecade() const;

    QSlider *slider() const { return m_slider; }
    QLineEdit *entry() const { return m_entry; }

signals:
    void valueChanged(double h);

private:
    void showValue();
    void takeEntry();

    Quantity m_quantity;
    double m_minimum;
    double m_maximum;
    QSlider *m_slider;
    QLineEdit *m_entry;
    double m_value;
    QString m_hint;  ///< the entry's tooltip
    QString m_typed; ///< the last valid entry, shown again while it still is the value
};

} // namespace fieldlab

#pragma once
// The step size h of one integrator: a logarithmic slider to sweep it by ear (a decade in 24
// notches, 1e-5 … 10) and an exact entry beside it ("0.01", "1/60", "2.5e-3") that keeps what was
// typed to the last bit.

#include <QWidget>

class QLineEdit;
class QSlider;

namespace fieldlab {

class StepSizeEditor : public QWidget {
    Q_OBJECT

public:
    explicit StepSizeEditor(QWidget *parent = nullptr);

    static constexpr double kMinimum = 1e-5; ///< smallest h on the slider
    static constexpr double kMaximum = 10;   ///< largest h on the slider
    static constexpr int kNotchesPerDecade = 24;

    double value() const { return m_value; }
    /// Sets h exactly (emits valueChanged when it differs); values outside the slider's range are
    /// kept as they are and pin the slider to its end.
    void setValue(double h);

    /// Parses an entry: a positive finite number or a quotient "a/b"; false for anything else.
    static bool parse(const QString &text, double &h);
    /// The slider notch nearest to h: round(24 · log10(h / 1e-5)), clamped to the slider.
    static int notchOf(double h);
    /// h at a notch: 1e-5 · 10^(notch / 24).
    static double valueOfNotch(int notch);

    QSlider *slider() const { return m_slider; }
    QLineEdit *entry() const { return m_entry; }

signals:
    void valueChanged(double h);

private:
    void showValue();
    void takeEntry();

    QSlider *m_slider;
    QLineEdit *m_entry;
    double m_value = 0.01;
    QString m_typed; ///< the last valid entry, shown again while it still is the value
};

} // namespace fieldlab

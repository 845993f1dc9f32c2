#pragma once
// A number typed in full: shown as the shortest text that reads back to the same double (1e+11,
// 6.283185307179586, 0.001), taken when Enter is pressed or the box is left. A spin box clamps
// and rounds (Robertson's t1 = 1e11 showed as 1e9, 1e-7 as 0.000000): a box must show the value in use.

#include <QLineEdit>

namespace fieldlab {

class NumberEdit : public QLineEdit {
    Q_OBJECT

public:
    explicit NumberEdit(QWidget *parent = nullptr);

    /// Shows v (no signal); the text reads back to v exactly.
    void setValue(double v);
    double value() const { return m_value; }

    /// The text of v that reads back to v: 'g' with the fewest digits that round-trip.
    static QString format(double v);
    /// A finite number in C-locale notation (2.5, -1e-3, 1E11); surrounding blanks ignored. While
    /// the window speaks French, a decimal comma is read too (2,5; 1,5e-3: one comma, no point),
    /// as a French user writes it; in English a comma stays refused (1,000 would be a thousand).
    /// The language is the process-wide installedLanguage() (translations.h), not an argument.
    static bool parse(const QString &text, double &value);

signals:
    /// A finite number different from the shown one was typed and taken.
    void valueEdited(double v);
    /// What was typed is not a number: the box shows the value in use again.
    void entryRefused(const QString &typed);

private:
    void takeEntry();

    double m_value = 0;
};

} // namespace fieldlab

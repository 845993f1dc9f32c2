#include "widgets/number_edit.h"

#include "widgets/translations.h"

#include <QLocale>

#include <cmath>

namespace fieldlab {

NumberEdit::NumberEdit(QWidget *parent) : QLineEdit(parent)
{
    setText(format(m_value));
    connect(this, &QLineEdit::editingFinished, this, &NumberEdit::takeEntry);
}

void NumberEdit::setValue(double v)
{
    m_value = v;
    setText(format(v));
    setCursorPosition(0); // a long text shows its start, not its last digits
}

QString NumberEdit::format(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }

bool NumberEdit::parse(const QString &text, double &value)
{
    QString number = text.trimmed();
    if (installedLanguage() == QLatin1String("fr") && number.count(QLatin1Char(',')) == 1 &&
        !number.contains(QLatin1Char('.')))
        number.replace(QLatin1Char(','), QLatin1Char('.'));
    bool ok = false;
    const double v = number.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return false;
    value = v;
    return true;
}

void NumberEdit::takeEntry()
{
    const QString typed = text();
    double v = 0;
    if (!parse(typed, v)) {
        setValue(m_value);
        emit entryRefused(typed);
        return;
    }
    if (v == m_value) {
        setValue(m_value); // " 2.50" shows as 2.5
        return;
    }
    m_value = v;
    setText(format(v));
    emit valueEdited(v);
}

} // namespace fieldlab

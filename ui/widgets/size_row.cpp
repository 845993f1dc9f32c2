#include "widgets/size_row.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>

#include <algorithm>

namespace fieldlab {

SizeRow::SizeRow(const QSize &size, QWidget *parent) : QWidget(parent)
{
    auto spin = [this](int value) {
        auto *box = new QSpinBox(this);
        box->setRange(kMinimumSide, kMaximumSide);
        box->setSuffix(tr(" px"));
        box->setValue(value);
        connect(box, &QSpinBox::valueChanged, this, &SizeRow::edited);
        return box;
    };
    m_width = spin(size.width());
    m_height = spin(size.height());
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(m_width);
    row->addWidget(new QLabel(QStringLiteral("×"), this));
    row->addWidget(m_height);
}

QSize SizeRow::size() const { return QSize(m_width->value(), m_height->value()); }

void SizeRow::setSizeQuietly(const QSize &size)
{
    const QSignalBlocker blockWidth(m_width), blockHeight(m_height);
    m_width->setValue(std::clamp(size.width(), kMinimumSide, kMaximumSide));
    m_height->setValue(std::clamp(size.height(), kMinimumSide, kMaximumSide));
}

} // namespace fieldlab

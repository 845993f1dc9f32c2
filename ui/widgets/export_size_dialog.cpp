#include "widgets/export_size_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>


namespace fieldlab {

ExportSizeDialog::ExportSizeDialog(const QSize &current, const QSize &initial, QWidget *parent) : QDialog(parent)
{
    setWindowTitle(tr("Export Size"));
    m_presets = new QComboBox(this);
    m_presets->addItem(tr("As the canvas (%1 × %2)").arg(current.width()).arg(current.height()), current);
    m_presets->addItem(tr("Slide, 1280 × 720"), QSize(1280, 720));
    m_presets->addItem(tr("Full HD, 1920 × 1080"), QSize(1920, 1080));
    m_presets->addItem(tr("Projector, 1920 × 1200"), QSize(1920, 1200));
    m_presets->addItem(tr("4K, 3840 × 2160"), QSize(3840, 2160));
    m_presets->addItem(tr("A4 landscape at 300 dpi, 3508 × 2480"), QSize(3508, 2480));
    m_presets->addItem(tr("Course-notes figure, 1200 × 900"), QSize(1200, 900));
    m_presets->addItem(tr("Custom"), QSize());
    m_size = new SizeRow(initial.isValid() ? initial : current, this);
    int match = m_presets->count() - 1;
    for (int i = 0; i + 1 < m_presets->count(); ++i)
        if (m_presets->itemData(i).toSize() == m_size->size()) {
            match = i;
            break;
        }
    m_presets->setCurrentIndex(match);

    auto *form = new QFormLayout;
    form->addRow(tr("Size"), m_presets);
    form->addRow(tr("Width × height"), m_size);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("Lines and text grow with the height, so a large export stays legible."), this));
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_presets, &QComboBox::currentIndexChanged, this, &ExportSizeDialog::choosePreset);
    // Typing a size that is no preset shows "Custom".
    connect(m_size, &SizeRow::edited, this, [this] {
        const QSize size = m_size->size();
        if (m_presets->currentData().toSize() == size)
            return;
        const QSignalBlocker block(m_presets);
        m_presets->setCurrentIndex(m_presets->count() - 1);
        for (int i = 0; i + 1 < m_presets->count(); ++i)
            if (m_presets->itemData(i).toSize() == size) {
                m_presets->setCurrentIndex(i);
                break;
            }
    });
}

void ExportSizeDialog::choosePreset(int index)
{
    const QSize size = m_presets->itemData(index).toSize();
    if (!size.isValid())
        return; // Custom: the boxes keep what they show
    m_size->setSizeQuietly(size);
}

QSize ExportSizeDialog::chosenSize() const { return m_size->size(); }

} // namespace fieldlab

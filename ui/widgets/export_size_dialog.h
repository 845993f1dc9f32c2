#pragma once
// The size of an exported picture: the canvas's own, a common screen or print size, or typed in
// pixels. SVG and PDF take it as their page size (at 96 dpi), so the picture is the same in all.

#include "widgets/size_row.h"

#include <QDialog>
#include <QSize>

class QComboBox;
class QSpinBox;

namespace fieldlab {

class ExportSizeDialog : public QDialog {
    Q_OBJECT

public:
    /// current: the canvas size, offered first; initial: the size shown (the last one exported).
    explicit ExportSizeDialog(const QSize &current, const QSize &initial, QWidget *parent = nullptr);

    static constexpr int kMinimumSide = SizeRow::kMinimumSide; ///< px
    static constexpr int kMaximumSide = SizeRow::kMaximumSide; ///< px

    QSize chosenSize() const;
    QComboBox *presets() const { return m_presets; }
    QSpinBox *widthBox() const { return m_size->widthBox(); }
    QSpinBox *heightBox() const { return m_size->heightBox(); }

private:
    void choosePreset(int index);

    QComboBox *m_presets;
    SizeRow *m_size;
};

} // namespace fieldlab

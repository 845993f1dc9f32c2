#pragma once
// A picture's size in pixels as the export dialogs ask for it: width × height, two spin boxes
// from ExportSizeDialog's smallest to its largest side.

#include <QSize>
#include <QWidget>

class QSpinBox;

namespace fieldlab {

class SizeRow : public QWidget {
    Q_OBJECT

public:
    /// size: the size shown first (each side clamped to the range).
    explicit SizeRow(const QSize &size, QWidget *parent = nullptr);

    static constexpr int kMinimumSide = 16;   ///< px
    static constexpr int kMaximumSide = 8192; ///< px: a 8192² RGBA image is 256 MiB, the most we allocate

    QSize size() const;
    /// Shows size without emitting the boxes' valueChanged (a preset chosen).
    void setSizeQuietly(const QSize &size);
    QSpinBox *widthBox() const { return m_width; }
    QSpinBox *heightBox() const { return m_height; }

signals:
    /// The user typed or stepped a side.
    void edited();

private:
    QSpinBox *m_width, *m_height;
};

} // namespace fieldlab

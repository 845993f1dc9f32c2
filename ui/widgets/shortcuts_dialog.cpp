#include "widgets/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QRegularExpression>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>

namespace fieldlab {

ShortcutsDialog::ShortcutsDialog(const QList<QAction *> &actions, QWidget *parent)
    : QDialog(parent), m_table(new QTableWidget(this))
{
    setWindowTitle(tr("Keyboard Shortcuts"));
    QList<QPair<QString, QString>> rows;
    QSet<const QAction *> seen;
    for (const QAction *a : actions) {
        if (a == nullptr || a->shortcuts().isEmpty() || seen.contains(a))
            continue;
        seen.insert(a);
        QStringList keys;
        for (const QKeySequence &k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        rows.push_back({keys.join(QStringLiteral(", ")), plainText(a)});
    }
    // The canvas's gestures are not actions: they are listed as the canvas handles them.
    rows.push_back({tr("Click"), tr("Drop a seed (drag it to move it)")});
    rows.push_back({tr("Right-click, Delete"), tr("Remove the seed under the mouse")});
    rows.push_back({tr("Wheel"), tr("Zoom about the cursor")});
    rows.push_back({tr("Middle-drag"), tr("Pan the view")});
    rows.push_back({tr("Drag (3-D view)"), tr("Rotate the camera about the box")});
    rows.push_back({tr("Wheel (3-D view)"), tr("Move the camera nearer or further")});
    rows.push_back({tr("0 (3-D view)"), tr("Reset the camera")});
    rows.push_back({tr("1, 2, 3 (3-D view)"), tr("Look at the i–j, i–k or j–k plane")});
    rows.push_back({tr("O (3-D view)"), tr("Switch between perspective and orthographic projection")});

    m_table->setColumnCount(2);
    m_table->setHorizontalHeaderLabels({tr("Keys"), tr("Action")});
    m_table->setRowCount(int(rows.size()));
    for (int r = 0; r < int(rows.size()); ++r) {
        for (int c = 0; c < 2; ++c) {
            auto *item = new QTableWidgetItem(c == 0 ? rows[r].first : rows[r].second);
            item->setFlags(Qt::ItemIsEnabled);
            m_table->setItem(r, c, item);
        }
    }
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->resizeColumnsToContents();
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->setMinimumSize(460, 420);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_table);
    layout->addWidget(buttons);
}

QList<QPair<QString, QString>> ShortcutsDialog::rows() const
{
    QList<QPair<QString, QString>> rows;
    for (int r = 0; r < m_table->rowCount(); ++r)
        rows.push_back({m_table->item(r, 0)->text(), m_table->item(r, 1)->text()});
    return rows;
}

QString ShortcutsDialog::plainText(const QAction *action)
{
    QString text = action->text();
    text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
    text.remove(QChar(0x2026)); // "…"
    return text.trimmed();
}

} // namespace fieldlab

#pragma once
// Help ▸ Keyboard Shortcuts: every action of the window that has a key, read from the actions
// themselves (so the list cannot drift from what the keys do), then the canvas's mouse gestures.

#include <QDialog>

class QAction;
class QTableWidget;

namespace fieldlab {

class ShortcutsDialog : public QDialog {
    Q_OBJECT

public:
    /// actions: in the order listed; those without a shortcut, and repeats, are left out.
    explicit ShortcutsDialog(const QList<QAction *> &actions, QWidget *parent = nullptr);

    /// The rows shown: the keys ("Space", "., Right") and what they do.
    QList<QPair<QString, QString>> rows() const;
    QTableWidget *table() const { return m_table; }

    /// An action's text as a sentence-free label: "&Open…" → "Open".
    static QString plainText(const QAction *action);

private:
    QTableWidget *m_table;
};

} // namespace fieldlab

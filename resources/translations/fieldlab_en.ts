<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>fieldlab::MainWindow</name>
    <message numerus="yes">
        <source>%n run(s) reached t = %1</source>
        <translation>
            <numerusform>%n run reached t = %1</numerusform>
            <numerusform>%n runs reached t = %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) reached t = %1 and t = %2</source>
        <translation>
            <numerusform>%n run reached t = %1 and t = %2</numerusform>
            <numerusform>%n runs reached t = %1 and t = %2</numerusform>
        </translation>
    </message>
</context>
</TS>

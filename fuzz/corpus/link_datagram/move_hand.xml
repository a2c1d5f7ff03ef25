<?xml version="1.0" encoding="UTF-8"?>
<command seq="18446744073709551615" type="move_hand" x="0.31" y="-0.05" z="0.12"/>
<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>Cli</name>
    <message>
        <source>poses, header theta_u,phi_u,theta_f,x_k,y_k,z_k (rad; tracker&apos;s hand position, m)</source>
        <translation>Posen, Kopfzeile theta_u,phi_u,theta_f,x_k,y_k,z_k (rad; Handposition des Trackers, m)</translation>
    </message>
    <message>
        <source>print these options and exit</source>
        <translation>diese Optionen ausgeben und beenden</translation>
    </message>
    <message>
        <source>usage: reachstim-cli %1</source>
        <translation>Aufruf: reachstim-cli %1</translation>
    </message>
    <message>
        <source>arguments:</source>
        <translation>Argumente:</translation>
    </message>
    <message>
        <source>options:</source>
        <translation>Optionen:</translation>
    </message>
    <message>
        <source>list the commands</source>
        <translation>die Befehle auflisten</translation>
    </message>
    <message>
        <source>ARX model (eq. 7) by instrumental variables</source>
        <translation>ARX-Modell (Gl. 7) mit instrumentellen Variablen</translation>
    </message>
    <message>
        <source>pole-placement RST design</source>
        <translation>RST-Reglerentwurf durch Polvorgabe</translation>
    </message>
    <message>
        <source>hand position (m) for angles (rad)</source>
        <translation>Handposition (m) zu Winkeln (rad)</translation>
    </message>
    <message>
        <source>angles (rad) for a hand position (m)</source>
        <translation>Winkel (rad) zu einer Handposition (m)</translation>
    </message>
    <message>
        <source>9-parameter kinematic calibration</source>
        <translation>kinematische Kalibrierung mit 9 Parametern</translation>
    </message>
    <message>
        <source>headless trials on a virtual patient, with their report files</source>
        <translation>Durchgänge ohne Oberfläche an einem virtuellen Patienten, mit ihren Berichtsdateien</translation>
    </message>
    <message>
        <source>S1-S5 x 5 trials, Tables 2-4</source>
        <translation>S1-S5 x 5 Durchgänge, Tabellen 2-4</translation>
    </message>
    <message>
        <source>stored trial(s) as report files</source>
        <translation>gespeicherte Durchgänge als Berichtsdateien</translation>
    </message>
    <message>
        <source>schema version and integrity of a database (exit 1 if damaged)</source>
        <translation>Schemaversion und Integrität einer Datenbank (Exit-Code 1, wenn beschädigt)</translation>
    </message>
    <message>
        <source>PDF session report (tables, angle/charge plots)</source>
        <translation>PDF-Sitzungsbericht (Tabellen, Winkel-/Ladungsdiagramme)</translation>
    </message>
    <message>
        <source>progress.csv and progress.pdf across sessions</source>
        <translation>progress.csv und progress.pdf über die Sitzungen</translation>
    </message>
    <message>
        <source>the action: check the file (the only one)</source>
        <translation>die Aktion: die Datei prüfen (die einzige)</translation>
    </message>
    <message>
        <source>the database file, opened read-only</source>
        <translation>die Datenbankdatei, nur lesend geöffnet</translation>
    </message>
    <message>
        <source>ARX numerator coefficient (identify&apos;s b0)</source>
        <translation>ARX-Zählerkoeffizient (b0 von identify)</translation>
    </message>
    <message>
        <source>ARX denominator coefficient (identify&apos;s a1)</source>
        <translation>ARX-Nennerkoeffizient (a1 von identify)</translation>
    </message>
    <message>
        <source>ARX denominator coefficient (identify&apos;s a2)</source>
        <translation>ARX-Nennerkoeffizient (a2 von identify)</translation>
    </message>
    <message>
        <source>10-90 % rise time of the pole pair A_cl1 (s)</source>
        <translation>10-90-%-Anstiegszeit des Polpaars A_cl1 (s)</translation>
    </message>
    <message>
        <source>damping factor of A_cl1</source>
        <translation>Dämpfungsfaktor von A_cl1</translation>
    </message>
    <message>
        <source>10-90 % rise time of the pole pair A_cl2, the anti-windup observer (s)</source>
        <translation>10-90-%-Anstiegszeit des Polpaars A_cl2, des Anti-Windup-Beobachters (s)</translation>
    </message>
    <message>
        <source>damping factor of A_cl2</source>
        <translation>Dämpfungsfaktor von A_cl2</translation>
    </message>
    <message>
        <source>%1 (default %2)</source>
        <translation>%1 (Standard %2)</translation>
    </message>
    <message>
        <source>dead time in samples, 1 to %1 (default %2)</source>
        <translation>Totzeit in Abtastwerten, 1 bis %1 (Standard %2)</translation>
    </message>
    <message>
        <source>the database file</source>
        <translation>die Datenbankdatei</translation>
    </message>
    <message>
        <source>the trial to export: the newest, or its id</source>
        <translation>der zu exportierende Durchgang: der neueste oder seine ID</translation>
    </message>
    <message>
        <source>instead of --trial: all trials of this session</source>
        <translation>statt --trial: alle Durchgänge dieser Sitzung</translation>
    </message>
    <message>
        <source>folder for the report files</source>
        <translation>Ordner für die Berichtsdateien</translation>
    </message>
    <message>
        <source>kinematic parameters (the JSON calibrate prints)</source>
        <translation>kinematische Parameter (das JSON, das calibrate ausgibt)</translation>
    </message>
    <message>
        <source>exoskeleton angles theta_u, phi_u, theta_f (rad)</source>
        <translation>Winkel des Exoskeletts theta_u, phi_u, theta_f (rad)</translation>
    </message>
    <message>
        <source>step response, header charge_uC,theta_u_rad, one row per 40 ms sample</source>
        <translation>Sprungantwort, Kopfzeile charge_uC,theta_u_rad, eine Zeile je Abtastwert (40 ms)</translation>
    </message>
    <message>
        <source>hand position in the global frame (m)</source>
        <translation>Handposition im globalen Koordinatensystem (m)</translation>
    </message>
    <message>
        <source>usage: reachstim-cli &lt;command&gt; [options]</source>
        <translation>Aufruf: reachstim-cli &lt;Befehl&gt; [Optionen]</translation>
    </message>
    <message>
        <source>commands:</source>
        <translation>Befehle:</translation>
    </message>
    <message>
        <source>the patient&apos;s (pseudonymised) code</source>
        <translation>der (pseudonymisierte) Code des Patienten</translation>
    </message>
    <message>
        <source>folder for progress.csv and progress.pdf</source>
        <translation>Ordner für progress.csv und progress.pdf</translation>
    </message>
    <message>
        <source>the session&apos;s id, or the newest session that holds a trial</source>
        <translation>die ID der Sitzung oder die neueste Sitzung mit einem Durchgang</translation>
    </message>
    <message>
        <source>the PDF file to write</source>
        <translation>die zu schreibende PDF-Datei</translation>
    </message>
    <message>
        <source>the paper&apos;s controller, without the brake-slip correction</source>
        <translation>der Regler der Veröffentlichung, ohne die Korrektur des Bremsschlupfs</translation>
    </message>
    <message>
        <source>trials per subject, 1 to 100 (default 5)</source>
        <translation>Durchgänge je Proband, 1 bis 100 (Standard 5)</translation>
    </message>
    <message>
        <source>seed of the virtual patients, a non-negative whole number (default 1)</source>
        <translation>Startwert (Seed) der virtuellen Patienten, eine nichtnegative ganze Zahl (Standard 1)</translation>
    </message>
    <message>
        <source>the task (resources/tasks/; default drinking)</source>
        <translation>die Aufgabe (resources/tasks/; Standard drinking)</translation>
    </message>
    <message>
        <source>the virtual patient (default S1)</source>
        <translation>der virtuelle Patient (Standard S1)</translation>
    </message>
    <message>
        <source>drinking (default), alarm_button, touch_body_spot, move_object or return_to_rest</source>
        <translation>drinking (Standard), alarm_button, touch_body_spot, move_object oder return_to_rest</translation>
    </message>
    <message>
        <source>trials, 1 to 100 (default 1)</source>
        <translation>Durchgänge, 1 bis 100 (Standard 1)</translation>
    </message>
    <message>
        <source>seed of the virtual patient, a non-negative whole number (default 1)</source>
        <translation>Startwert (Seed) des virtuellen Patienten, eine nichtnegative ganze Zahl (Standard 1)</translation>
    </message>
    <message>
        <source>run the trials at 25 Hz wall clock through the real-time runner</source>
        <translation>die Durchgänge mit 25 Hz in Echtzeit über den Echtzeit-Runner ausführen</translation>
    </message>
    <message>
        <source>start from an earlier set-up (a calibration.json)</source>
        <translation>von einer früheren Einrichtung ausgehen (eine calibration.json)</translation>
    </message>
    <message>
        <source>record every trial into this database while it runs</source>
        <translation>jeden Durchgang während des Laufs in diese Datenbank aufzeichnen</translation>
    </message>
    <message>
        <source>with --db: store the run as one session of this patient</source>
        <translation>mit --db: den Lauf als eine Sitzung dieses Patienten speichern</translation>
    </message>
    <message>
        <source>with --patient: the session&apos;s date (default today)</source>
        <translation>mit --patient: das Datum der Sitzung (Standard heute)</translation>
    </message>
    <message>
        <source>the virtual patient behind a RehaStim 1 and the exoskeleton board on pseudo-terminals</source>
        <translation>der virtuelle Patient hinter einem RehaStim 1 und der Exoskelett-Platine auf Pseudo-Terminals</translation>
    </message>
    <message>
        <source>bench check of one channel on a real stimulator (ramp, hold, Stop)</source>
        <translation>Prüfung eines Kanals an einem echten Stimulator (Rampe, Halten, Stopp)</translation>
    </message>
    <message>
        <source>folder for the files rehastim1 and exoboard, each holding its device&apos;s path</source>
        <translation>Ordner für die Dateien rehastim1 und exoboard, jede mit dem Pfad ihres Geräts</translation>
    </message>
    <message>
        <source>the stimulator: rehastim1:PORT, rehastim2:PORT or rehamove3:PORT</source>
        <translation>der Stimulator: rehastim1:PORT, rehastim2:PORT oder rehamove3:PORT</translation>
    </message>
    <message>
        <source>1 biceps, 2 anterior deltoid, 3 posterior deltoid, 4 medial deltoid</source>
        <translation>1 Bizeps, 2 vorderer Deltamuskel, 3 hinterer Deltamuskel, 4 mittlerer Deltamuskel</translation>
    </message>
    <message>
        <source>charge to ramp up to and hold (uC, at most 40)</source>
        <translation>Ladung, bis zu der hochgefahren und die gehalten wird (uC, höchstens 40)</translation>
    </message>
    <message>
        <source>length of the run, ramp included (s)</source>
        <translation>Dauer des Laufs, Rampe eingeschlossen (s)</translation>
    </message>
    <message>
        <source>acknowledgement wait per command (default: the device&apos;s)</source>
        <translation>Wartezeit auf die Quittung je Befehl (Vorgabe: die des Geräts)</translation>
    </message>
    <message>
        <source>run on this stimulator (rehastim1:PORT, rehastim2:PORT or rehamove3:PORT); needs --exoskeleton and --calibration</source>
        <translation>an diesem Stimulator ausführen (rehastim1:PORT, rehastim2:PORT oder rehamove3:PORT); braucht --exoskeleton und --calibration</translation>
    </message>
    <message>
        <source>run on this exoskeleton (exoboard:PORT[@BAUD])</source>
        <translation>an diesem Exoskelett ausführen (exoboard:PORT[@BAUD])</translation>
    </message>
    <message>
        <source>with hardware: where an object of the task stands (global frame, m); repeatable</source>
        <translation>mit Hardware: wo ein Gegenstand der Aufgabe steht (globales System, m); wiederholbar</translation>
    </message>
    <message>
        <source>instead of S1-S5, subjects sampled inside the cohort ranges from --seed</source>
        <translation>statt S1-S5 Probanden, die aus --seed innerhalb der Kohortenbereiche gezogen werden</translation>
    </message>
    <message>
        <source>with --cohort: subjects, 1 to 999 (default 20)</source>
        <translation>mit --cohort: Probanden, 1 bis 999 (Vorgabe 20)</translation>
    </message>
    <message>
        <source>folder for S1 ... S5 (R01 ... with --cohort), tables.md and tables.csv</source>
        <translation>Ordner für S1 ... S5 (R01 ... mit --cohort), tables.md und tables.csv</translation>
    </message>
    <message>
        <source>the virtual patient (default S1); random:SEED is R01 of study --cohort random --seed SEED</source>
        <translation>der virtuelle Patient (Vorgabe S1); random:SEED ist R01 von study --cohort random --seed SEED</translation>
    </message>
    <message>
        <source>a fault drill on the virtual patient at T s of the task clock; repeatable (KIND: estop, encoder_freeze, encoder_nan, encoder_jump, stim_no_ack, stim_unplugged, brake_open:JOINT, extra_load:JOINT:NM, tracker_lost; docs/SAFETY.md)</source>
        <translation>eine Fehlerübung am virtuellen Patienten bei T s der Aufgabenuhr; wiederholbar (ART: estop, encoder_freeze, encoder_nan, encoder_jump, stim_no_ack, stim_unplugged, brake_open:JOINT, extra_load:JOINT:NM, tracker_lost; docs/SAFETY.md)</translation>
    </message>
    <message>
        <source>randomised trials with faults, each checked for the safety property</source>
        <translation>randomisierte Durchgänge mit Fehlern, jeder auf die Sicherheitseigenschaft geprüft</translation>
    </message>
    <message>
        <source>trials, 1 to 100000</source>
        <translation>Durchgänge, 1 bis 100000</translation>
    </message>
    <message>
        <source>seed of the subjects and faults, a non-negative whole number</source>
        <translation>Startwert der Probanden und Fehler, eine nichtnegative ganze Zahl</translation>
    </message>
    <message>
        <source>also write each trial&apos;s files into DIR/T0001 ...</source>
        <translation>auch die Dateien jedes Durchgangs in DIR/T0001 ... schreiben</translation>
    </message>
    <message>
        <source>folder for soak.csv and summary.json</source>
        <translation>Ordner für soak.csv und summary.json</translation>
    </message>
    <message>
        <source>listen for the MUNDUS central controller&apos;s datagrams during the task (runs on the wall clock; docs/MODULE_LINK.md)</source>
        <translation>während der Aufgabe auf die Datagramme der zentralen MUNDUS-Steuerung hören (läuft in Echtzeit; docs/MODULE_LINK.md)</translation>
    </message>
    <message>
        <source>with --link: the HMAC-SHA256 key (the file&apos;s bytes without a trailing newline)</source>
        <translation>mit --link: der HMAC-SHA256-Schlüssel (die Bytes der Datei ohne abschließenden Zeilenumbruch)</translation>
    </message>
    <message>
        <source>colour-marker positions (camera frame, m) of a recorded RGB-D sequence</source>
        <translation>Positionen der Farbmarker (Kamerasystem, m) einer aufgezeichneten RGB-D-Sequenz</translation>
    </message>
    <message>
        <source>the recorded folder: intrinsics.json, markers.json, frames.csv and its PNGs</source>
        <translation>der aufgezeichnete Ordner: intrinsics.json, markers.json, frames.csv und seine PNGs</translation>
    </message>
    <message>
        <source>the marker positions, one row per frame and marker</source>
        <translation>die Markerpositionen, eine Zeile je Bild und Marker</translation>
    </message>
    <message>
        <source>the camera that sees the hand and the objects during the trials (kinect1[:DIR] or replay:DIR; docs/CAMERA_TRACKER.md)</source>
        <translation>die Kamera, die während der Durchgänge Hand und Gegenstände sieht (kinect1[:DIR] oder replay:DIR; docs/CAMERA_TRACKER.md)</translation>
    </message>
    <message>
        <source>no trial-to-trial learning of the start charges (as trial)</source>
        <translation>kein Lernen der Startladungen von Durchgang zu Durchgang (wie bei trial)</translation>
    </message>
    <message>
        <source>each repetition starts the rotation and elbow from the paper&apos;s rule, not from what the earlier repetitions of the same movement needed</source>
        <translation>jede Wiederholung beginnt Rotation und Ellbogen nach der Regel der Veröffentlichung, nicht mit dem, was frühere Wiederholungen derselben Bewegung brauchten</translation>
    </message>
    <message>
        <source>rest between trials in seconds, 0 to 600 (default 60; shorter rests tire the muscles)</source>
        <translation>Pause zwischen den Durchgängen in Sekunden, 0 bis 600 (Standard 60; kürzere Pausen ermüden die Muskeln)</translation>
    </message>
    <message>
        <source>the virtual patient tires X times faster and recovers X times slower, 1 to 20 (default 1)</source>
        <translation>der virtuelle Patient ermüdet X-mal schneller und erholt sich X-mal langsamer, 1 bis 20 (Standard 1)</translation>
    </message>
    <message>
        <source>auto: when the fatigue watch warns, identify the shoulder&apos;s step response again before the next trial (default off)</source>
        <translation>auto: wenn die Ermüdungsüberwachung warnt, die Sprungantwort der Schulter vor dem nächsten Durchgang erneut identifizieren (Standard off)</translation>
    </message>
    <message>
        <source>reachstim (default): ours; paper: the paper&apos;s controllers with its printed constants, no slip correction, lock anticipation or settle watch</source>
        <translation>reachstim (Standard): unsere; paper: die Regler der Veröffentlichung mit ihren gedruckten Konstanten, ohne Schlupfkorrektur, Sperrvorgriff oder Beruhigungsüberwachung</translation>
    </message>
    <message>
        <source>our controller without the tracker&apos;s final correction of each movement (the paper&apos;s never has it)</source>
        <translation>unser Regler ohne die abschließende Korrektur jeder Bewegung durch den Tracker (der Regler der Veröffentlichung hat sie nie)</translation>
    </message>
    <message>
        <source>how the set-up&apos;s 12 calibration poses carry the arm&apos;s weight: resting in the shells (ours, the default), or held by the therapist&apos;s hands (the paper&apos;s; the default with --controller paper)</source>
        <translation>wie die 12 Kalibrierposen der Einrichtung das Gewicht des Arms tragen: in den Schalen ruhend (unsere, Standard) oder von den Händen der Therapeutin gehalten (die der Veröffentlichung; Standard mit --controller paper)</translation>
    </message>
</context>
<context>
    <name>EventMarkers</name>
    <message>
        <source>info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <source>answer</source>
        <translation>Antwort</translation>
    </message>
    <message>
        <source>slip</source>
        <translation>Schlupf</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>NOT-AUS</translation>
    </message>
    <message>
        <source>overrun</source>
        <translation>Zeitüberschreitung</translation>
    </message>
    <message>
        <source>fatigue</source>
        <translation>Ermüdung</translation>
    </message>
</context>
<context>
    <name>TaskTexts</name>
    <message>
        <source>Grasp the cup handle.</source>
        <translation>Greifen Sie den Henkel der Tasse.</translation>
    </message>
    <message>
        <source>Let go of the cup.</source>
        <translation>Lassen Sie die Tasse los.</translation>
    </message>
    <message>
        <source>Finished drinking? GO puts the cup back.</source>
        <translation>Fertig getrunken? WEITER stellt die Tasse zurück.</translation>
    </message>
    <message>
        <source>Grasp the object.</source>
        <translation>Greifen Sie den Gegenstand.</translation>
    </message>
    <message>
        <source>Let go of the object.</source>
        <translation>Lassen Sie den Gegenstand los.</translation>
    </message>
    <message>
        <source>Touch the spot now.</source>
        <translation>Berühren Sie jetzt die Stelle.</translation>
    </message>
    <message>
        <source>Open the hand.</source>
        <translation>Öffnen Sie die Hand.</translation>
    </message>
    <message>
        <source>Close the hand.</source>
        <translation>Schließen Sie die Hand.</translation>
    </message>
    <message>
        <source>Drink from a cup</source>
        <translation>Aus einer Tasse trinken</translation>
    </message>
    <message>
        <source>Move an object on the table</source>
        <translation>Einen Gegenstand auf dem Tisch versetzen</translation>
    </message>
    <message>
        <source>Push the alarm button</source>
        <translation>Den Notrufknopf drücken</translation>
    </message>
    <message>
        <source>Touch a spot on the body</source>
        <translation>Eine Stelle am Körper berühren</translation>
    </message>
    <message>
        <source>above the button</source>
        <translation>über dem Knopf</translation>
    </message>
    <message>
        <source>above the object</source>
        <translation>über dem Gegenstand</translation>
    </message>
    <message>
        <source>above the table</source>
        <translation>über dem Tisch</translation>
    </message>
    <message>
        <source>above the target</source>
        <translation>über dem Ziel</translation>
    </message>
    <message>
        <source>approach</source>
        <translation>Annäherung</translation>
    </message>
    <message>
        <source>back up</source>
        <translation>Zurückziehen</translation>
    </message>
    <message>
        <source>leave</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>lift</source>
        <translation>Anheben</translation>
    </message>
    <message>
        <source>mouth</source>
        <translation>Mund</translation>
    </message>
    <message>
        <source>object</source>
        <translation>Gegenstand</translation>
    </message>
    <message>
        <source>place</source>
        <translation>Abstellen</translation>
    </message>
    <message>
        <source>press</source>
        <translation>Drücken</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>Ruhe</translation>
    </message>
    <message>
        <source>retract</source>
        <translation>Zurücknehmen</translation>
    </message>
    <message>
        <source>touch</source>
        <translation>Berühren</translation>
    </message>
    <message>
        <source>no task</source>
        <translation>keine Aufgabe</translation>
    </message>
    <message>
        <source>ready: waiting for START</source>
        <translation>bereit: wartet auf START</translation>
    </message>
    <message>
        <source>confirming the start</source>
        <translation>Start wird bestätigt</translation>
    </message>
    <message>
        <source>moving the arm</source>
        <translation>Arm wird bewegt</translation>
    </message>
    <message>
        <source>waiting for the hand</source>
        <translation>wartet auf die Hand</translation>
    </message>
    <message>
        <source>waiting for GO or STOP</source>
        <translation>wartet auf WEITER oder STOPP</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>stopped by the user</source>
        <translation>vom Anwender gestoppt</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-AUS</translation>
    </message>
    <message>
        <source>nothing (the system is busy)</source>
        <translation>nichts (das System ist beschäftigt)</translation>
    </message>
    <message>
        <source>select START</source>
        <translation>START wählen</translation>
    </message>
    <message>
        <source>confirm or cancel the task</source>
        <translation>die Aufgabe bestätigen oder abbrechen</translation>
    </message>
    <message>
        <source>answer GO or STOP</source>
        <translation>mit WEITER oder STOPP antworten</translation>
    </message>
    <message>
        <source>do the hand action, then report it done</source>
        <translation>die Handbewegung ausführen und dann als erledigt melden</translation>
    </message>
    <message>
        <source>Return the arm to rest</source>
        <translation>Den Arm in die Ruheposition zurückführen</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>Not-Aus</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>emergency button</source>
        <translation>Not-Aus-Taste</translation>
    </message>
    <message>
        <source>gaze screen&apos;s emergency icon</source>
        <translation>Not-Aus-Symbol des Blicksteuerungsbildschirms</translation>
    </message>
    <message>
        <source>keyboard</source>
        <translation>Tastatur</translation>
    </message>
    <message>
        <source>network stop message</source>
        <translation>Stopp-Nachricht über das Netzwerk</translation>
    </message>
    <message>
        <source>software</source>
        <translation>Software</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>ReachStim on the virtual patient</source>
        <translation>ReachStim am virtuellen Patienten</translation>
    </message>
    <message>
        <source>Run faster than real time (virtual clock).</source>
        <translation>Schneller als Echtzeit laufen (virtuelle Uhr).</translation>
    </message>
    <message>
        <source>Speed of the fast mode.</source>
        <translation>Geschwindigkeit des Schnellmodus.</translation>
    </message>
    <message>
        <source>Virtual patient S1..S5.</source>
        <translation>Virtueller Patient S1..S5.</translation>
    </message>
    <message>
        <source>Virtual patient seed.</source>
        <translation>Startwert (Seed) des virtuellen Patienten.</translation>
    </message>
    <message>
        <source>User-interface language: system (the system locale), en, de or it.</source>
        <translation>Sprache der Oberfläche: system (Systemsprache), en, de oder it.</translation>
    </message>
    <message>
        <source>Unknown language &apos;%1&apos;: use %2.</source>
        <translation>Unbekannte Sprache „%1“: verwenden Sie %2.</translation>
    </message>
    <message>
        <source>Record into this SQLite file (default: the stored preference).</source>
        <translation>In diese SQLite-Datei aufzeichnen (Standard: die gespeicherte Einstellung).</translation>
    </message>
    <message>
        <source>The devices: sim (the virtual patient, the default).</source>
        <translation>Die Geräte: sim (der virtuelle Patient, Standard).</translation>
    </message>
    <message>
        <source>The devices could not be opened: %1</source>
        <translation>Die Geräte konnten nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>A real stimulator in place of the backend&apos;s own: rehastim1:PORT, rehastim2:PORT or rehamove3:PORT.</source>
        <translation>Ein echter Stimulator statt des eigenen des Backends: rehastim1:PORT, rehastim2:PORT oder rehamove3:PORT.</translation>
    </message>
    <message>
        <source>A real exoskeleton in place of the backend&apos;s own: exoboard:PORT[@BAUD].</source>
        <translation>Ein echtes Exoskelett statt des eigenen des Backends: exoboard:PORT[@BAUD].</translation>
    </message>
    <message>
        <source>The gaze source: mouse (the default) or pupil:tcp://HOST:PORT[/SURFACE].</source>
        <translation>Die Blickquelle: mouse (Standard) oder pupil:tcp://HOST:PORT[/SURFACE].</translation>
    </message>
    <message>
        <source>Listen for the MUNDUS central controller&apos;s datagrams: udp:HOST:PORT.</source>
        <translation>Auf die Datagramme der zentralen MUNDUS-Steuerung hören: udp:HOST:PORT.</translation>
    </message>
    <message>
        <source>The link&apos;s HMAC-SHA256 key file (needed off loopback).</source>
        <translation>Die Schlüsseldatei (HMAC-SHA256) der Verbindung (nötig außerhalb von Loopback).</translation>
    </message>
    <message>
        <source>A camera in place of the backend&apos;s hand tracker: kinect1[:DIR] or replay:DIR.</source>
        <translation>Eine Kamera anstelle des Handtrackers des Backends: kinect1[:DIR] oder replay:DIR.</translation>
    </message>
</context>
<context>
    <name>reachstim::ArmView</name>
    <message>
        <source>Top view (forward up)</source>
        <translation>Draufsicht (vorne oben)</translation>
    </message>
    <message>
        <source>Side view (forward right)</source>
        <translation>Seitenansicht (vorne rechts)</translation>
    </message>
    <message>
        <source>no pose</source>
        <translation>keine Pose</translation>
    </message>
</context>
<context>
    <name>reachstim::EmergencyStopButton</name>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-AUS</translation>
    </message>
    <message>
        <source>Stops all stimulation and locks every brake at once (Space or Esc)</source>
        <translation>Beendet sofort jede Stimulation und blockiert alle Bremsen (Leertaste oder Esc)</translation>
    </message>
</context>
<context>
    <name>reachstim::GazeScreen</name>
    <message>
        <source>Cup</source>
        <translation>Tasse</translation>
    </message>
    <message>
        <source>Object to move</source>
        <translation>Zu versetzender Gegenstand</translation>
    </message>
    <message>
        <source>Alarm button</source>
        <translation>Notrufknopf</translation>
    </message>
    <message>
        <source>Touch body spot</source>
        <translation>Körperstelle berühren</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Ruheposition</translation>
    </message>
    <message>
        <source>EMERGENCY
STOP</source>
        <translation>NOT-
AUS</translation>
    </message>
    <message>
        <source>START</source>
        <translation>START</translation>
    </message>
    <message>
        <source>CONFIRM</source>
        <translation>BESTÄTIGEN</translation>
    </message>
    <message>
        <source>BACK</source>
        <translation>ZURÜCK</translation>
    </message>
    <message>
        <source>CANCEL</source>
        <translation>ABBRECHEN</translation>
    </message>
    <message>
        <source>GO</source>
        <translation>WEITER</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Look at START to begin.</source>
        <translation>Schauen Sie auf START, um zu beginnen.</translation>
    </message>
    <message>
        <source>Start? Look at CONFIRM or CANCEL.</source>
        <translation>Starten? Schauen Sie auf BESTÄTIGEN oder ABBRECHEN.</translation>
    </message>
    <message>
        <source>Look at what you want to reach.</source>
        <translation>Schauen Sie auf das, was Sie erreichen möchten.</translation>
    </message>
    <message>
        <source>%1? Look at CONFIRM or CANCEL.</source>
        <translation>%1? Schauen Sie auf BESTÄTIGEN oder ABBRECHEN.</translation>
    </message>
    <message>
        <source>Moving. Look at EMERGENCY STOP to stop everything.</source>
        <translation>Bewegung läuft. Schauen Sie auf NOT-AUS, um alles anzuhalten.</translation>
    </message>
    <message>
        <source>Continue?</source>
        <translation>Fortfahren?</translation>
    </message>
    <message>
        <source>Emergency stop: stimulation off, brakes locked.
The therapist restarts the system.</source>
        <translation>Not-Aus: Stimulation aus, Bremsen blockiert.
Der Therapeut startet das System neu.</translation>
    </message>
    <message>
        <source>no camera image: placeholder table</source>
        <translation>kein Kamerabild: Platzhalter-Tisch</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::BedsideController</name>
    <message>
        <source>The 25 Hz loop did not start: %1</source>
        <translation>Die 25-Hz-Schleife ist nicht gestartet: %1</translation>
    </message>
    <message>
        <source>No stimulator, exoskeleton and tracker to work with (%1).</source>
        <translation>Kein Stimulator, Exoskelett und Tracker zum Arbeiten vorhanden (%1).</translation>
    </message>
    <message>
        <source>The fast mode runs a simulated world faster than real time; %1 has none.</source>
        <translation>Der Schnellmodus lässt eine simulierte Welt schneller als in Echtzeit laufen; %1 hat keine.</translation>
    </message>
    <message>
        <source>Fault drills are for the virtual patient; %1 cannot break on request.</source>
        <translation>Fehlerübungen gibt es nur am virtuellen Patienten; %1 kann nicht auf Wunsch ausfallen.</translation>
    </message>
    <message>
        <source>Too many faults waiting to be armed; try again.</source>
        <translation>Zu viele Fehler warten auf das Auslösen; bitte erneut versuchen.</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::DeviceStatusPanel</name>
    <message>
        <source>idle</source>
        <translation>inaktiv</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;SAFE STATE: stimulation off, brakes locked%1&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c62828&apos;&gt;SICHERER ZUSTAND: Stimulation aus, Bremsen blockiert%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Virtual patient</source>
        <translation>Virtueller Patient</translation>
    </message>
    <message>
        <source>Stimulator</source>
        <translation>Stimulator</translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation>Exoskelett</translation>
    </message>
    <message>
        <source>Tracker</source>
        <translation>Tracker</translation>
    </message>
    <message>
        <source>Gaze</source>
        <translation>Blick</translation>
    </message>
    <message>
        <source>LOST</source>
        <translation>GETRENNT</translation>
    </message>
    <message>
        <source>no valid encoder angles</source>
        <translation>keine gültigen Winkel der Encoder</translation>
    </message>
    <message>
        <source>not acknowledging</source>
        <translation>quittiert nicht</translation>
    </message>
    <message>
        <source>hand not seen</source>
        <translation>Hand nicht gesehen</translation>
    </message>
    <message>
        <source>%1 lost: %2</source>
        <translation>%1 getrennt: %2</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::FaultDrillDialog</name>
    <message>
        <source>Emergency stop pressed</source>
        <translation>Not-Aus gedrückt</translation>
    </message>
    <message>
        <source>Encoders freeze</source>
        <translation>Encoder frieren ein</translation>
    </message>
    <message>
        <source>An encoder reports no number</source>
        <translation>Ein Encoder meldet keine Zahl</translation>
    </message>
    <message>
        <source>An encoder jumps by 20°</source>
        <translation>Ein Encoder springt um 20°</translation>
    </message>
    <message>
        <source>Stimulator stops acknowledging</source>
        <translation>Stimulator quittiert nicht mehr</translation>
    </message>
    <message>
        <source>Stimulator unplugged</source>
        <translation>Stimulator ausgesteckt</translation>
    </message>
    <message>
        <source>A brake fails open</source>
        <translation>Eine Bremse versagt (offen)</translation>
    </message>
    <message>
        <source>Extra load on a joint</source>
        <translation>Zusätzliche Last an einem Gelenk</translation>
    </message>
    <message>
        <source>Tracker loses the hand</source>
        <translation>Tracker verliert die Hand</translation>
    </message>
    <message>
        <source>shoulder elevation</source>
        <translation>Schulterelevation</translation>
    </message>
    <message>
        <source>shoulder rotation</source>
        <translation>Schulterrotation</translation>
    </message>
    <message>
        <source>elbow</source>
        <translation>Ellbogen</translation>
    </message>
    <message>
        <source>Fault drill (virtual patient)</source>
        <translation>Fehlerübung (virtueller Patient)</translation>
    </message>
    <message>
        <source>Break the virtual patient on purpose and watch ReachStim stop safely: the header names the cause. Repair the devices, then reset the safe state.</source>
        <translation>Den virtuellen Patienten absichtlich stören und zusehen, wie ReachStim sicher anhält: die Kopfzeile nennt die Ursache. Danach die Geräte reparieren und den sicheren Zustand zurücksetzen.</translation>
    </message>
    <message>
        <source> Nm</source>
        <translation> Nm</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>now</source>
        <translation>sofort</translation>
    </message>
    <message>
        <source>Fault:</source>
        <translation>Fehler:</translation>
    </message>
    <message>
        <source>Joint:</source>
        <translation>Gelenk:</translation>
    </message>
    <message>
        <source>Extra torque:</source>
        <translation>Zusätzliches Moment:</translation>
    </message>
    <message>
        <source>After:</source>
        <translation>Nach:</translation>
    </message>
    <message>
        <source>Arm fault</source>
        <translation>Fehler scharf schalten</translation>
    </message>
    <message>
        <source>Repair all devices</source>
        <translation>Alle Geräte reparieren</translation>
    </message>
    <message>
        <source>Devices repaired; faults not injected yet dropped. Reset the safe state to go on.</source>
        <translation>Geräte repariert; noch nicht ausgelöste Fehler verworfen. Zum Weitermachen den sicheren Zustand zurücksetzen.</translation>
    </message>
    <message>
        <source>Injected %1 faults, the last: %2.</source>
        <translation>%1 Fehler ausgelöst, der letzte: %2.</translation>
    </message>
    <message>
        <source>Injected: %1.</source>
        <translation>Ausgelöst: %1.</translation>
    </message>
    <message>
        <source>Not armed: %1</source>
        <translation>Nicht scharf geschaltet: %1</translation>
    </message>
    <message>
        <source>Armed: %1, in %2 s.</source>
        <translation>Scharf geschaltet: %1, in %2 s.</translation>
    </message>
    <message>
        <source>Armed: %1, now.</source>
        <translation>Scharf geschaltet: %1, sofort.</translation>
    </message>
    <message>
        <source>Fault drill: %1</source>
        <translation>Fehlerübung: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::GazeLink</name>
    <message>
        <source>Please wait: the arm is moving.</source>
        <translation>Bitte warten: Der Arm bewegt sich.</translation>
    </message>
    <message>
        <source>Gaze choice &apos;%1&apos; starts no task.</source>
        <translation>Die Blickauswahl „%1“ startet keine Aufgabe.</translation>
    </message>
    <message>
        <source>Eye tracker: tracking (%1).</source>
        <translation>Eyetracker: verfolgt (%1).</translation>
    </message>
    <message>
        <source>Eye tracker lost: the selection was cancelled. The mouse is the gaze until it is back.</source>
        <translation>Eyetracker verloren: die Auswahl wurde abgebrochen. Bis er zurück ist, dient die Maus als Blick.</translation>
    </message>
    <message>
        <source>Eye tracker lost. The mouse is the gaze until it is back.</source>
        <translation>Eyetracker verloren. Bis er zurück ist, dient die Maus als Blick.</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::GuiRecording</name>
    <message numerus="yes">
        <source>%n trial(s) of an earlier run was interrupted and kept (marked interrupted).</source>
        <translation>
            <numerusform>%n Durchgang eines früheren Laufs wurde unterbrochen und behalten (als unterbrochen markiert).</numerusform>
            <numerusform>%n Durchgänge eines früheren Laufs wurden unterbrochen und behalten (als unterbrochen markiert).</numerusform>
        </translation>
    </message>
    <message>
        <source>Session %1 of patient %2 started.</source>
        <translation>Sitzung %1 von Patient %2 gestartet.</translation>
    </message>
    <message>
        <source>Recording failed: the trial stops at the end of this movement and holds the arm.</source>
        <translation>Aufzeichnung fehlgeschlagen: Der Durchgang endet nach dieser Bewegung und hält den Arm.</translation>
    </message>
    <message>
        <source>Recording failed: the trial was stopped now.</source>
        <translation>Aufzeichnung fehlgeschlagen: Der Durchgang wurde sofort angehalten.</translation>
    </message>
    <message>
        <source>Trial %1 stored (%2, %3 samples, %4 records lost).</source>
        <translation>Durchgang %1 gespeichert (%2, %3 Abtastwerte, %4 Datensätze verloren).</translation>
    </message>
    <message>
        <source>Trial %1 could not be closed: %2. What was written is kept.</source>
        <translation>Durchgang %1 konnte nicht abgeschlossen werden: %2. Das bereits Geschriebene bleibt erhalten.</translation>
    </message>
    <message>
        <source>Calibration %1 stored with the session.</source>
        <translation>Kalibrierung %1 mit der Sitzung gespeichert.</translation>
    </message>
    <message>
        <source>The calibration was not stored in the database: %1</source>
        <translation>Die Kalibrierung wurde nicht in der Datenbank gespeichert: %1</translation>
    </message>
    <message>
        <source>Recording failed: %1. What was recorded so far is kept. Stop the trial at the end of this movement or now?</source>
        <translation>Aufzeichnung fehlgeschlagen: %1. Das bisher Aufgezeichnete bleibt erhalten. Den Durchgang nach dieser Bewegung oder sofort anhalten?</translation>
    </message>
    <message>
        <source>Recording trial %1: %2 samples written, %3 lost.</source>
        <translation>Aufzeichnung Durchgang %1: %2 Abtastwerte geschrieben, %3 verloren.</translation>
    </message>
    <message>
        <source>Writes are failing and are retried.</source>
        <translation>Schreibvorgänge schlagen fehl und werden wiederholt.</translation>
    </message>
    <message>
        <source>Recording into %1</source>
        <translation>Aufzeichnung in %1</translation>
    </message>
    <message>
        <source>Not recording: %1. The file was left untouched.</source>
        <translation>Keine Aufzeichnung: %1. Die Datei wurde nicht verändert.</translation>
    </message>
    <message>
        <source>Not recording: no database file was chosen.</source>
        <translation>Keine Aufzeichnung: Es wurde keine Datenbankdatei gewählt.</translation>
    </message>
    <message>
        <source>Patient %1, session %2 of %3%4</source>
        <translation>Patient %1, Sitzung %2 vom %3%4</translation>
    </message>
    <message>
        <source>, therapist %1</source>
        <translation>, Therapeut %1</translation>
    </message>
    <message>
        <source>No patient chosen: trials are recorded without a session.</source>
        <translation>Kein Patient gewählt: Durchgänge werden ohne Sitzung aufgezeichnet.</translation>
    </message>
    <message numerus="yes">
        <source>The virtual patient is as on %1 after %n earlier session(s): electrodes placed again, the day&apos;s fatigue, the training so far.</source>
        <translation>
            <numerusform>Der virtuelle Patient ist wie am %1 nach %n früheren Sitzung: Elektroden neu angelegt, die Ermüdung des Tages, das bisherige Training.</numerusform>
            <numerusform>Der virtuelle Patient ist wie am %1 nach %n früheren Sitzungen: Elektroden neu angelegt, die Ermüdung des Tages, das bisherige Training.</numerusform>
        </translation>
    </message>
    <message>
        <source>The database server is unreachable: the samples wait in memory and are written when it is back.</source>
        <translation>Der Datenbankserver ist nicht erreichbar: Die Messwerte warten im Speicher und werden geschrieben, sobald er wieder da ist.</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::MainWindow</name>
    <message>
        <source>ReachStim</source>
        <translation>ReachStim</translation>
    </message>
    <message>
        <source>1  Set-up</source>
        <translation>1  Einrichtung</translation>
    </message>
    <message>
        <source>2  Task trial</source>
        <translation>2  Aufgabendurchgang</translation>
    </message>
    <message>
        <source>3  Results</source>
        <translation>3  Ergebnisse</translation>
    </message>
    <message>
        <source>Safe state reset by the therapist.</source>
        <translation>Sicherer Zustand vom Therapeuten zurückgesetzt.</translation>
    </message>
    <message>
        <source>Trial %1 %2: %3 movements.</source>
        <translation>Durchgang %1 %2: %3 Bewegungen.</translation>
    </message>
    <message>
        <source>real time, 25 Hz</source>
        <translation>Echtzeit, 25 Hz</translation>
    </message>
    <message>
        <source>fast mode, %1× real time</source>
        <translation>Schnellmodus, %1× Echtzeit</translation>
    </message>
    <message>
        <source>&lt;b&gt;Patient:&lt;/b&gt; %1 (virtual patient, seed %2) &amp;nbsp; &lt;b&gt;Session:&lt;/b&gt; %3 &amp;nbsp; &lt;b&gt;Loop:&lt;/b&gt; %4</source>
        <translation>&lt;b&gt;Patient:&lt;/b&gt; %1 (virtueller Patient, Seed %2) &amp;nbsp; &lt;b&gt;Sitzung:&lt;/b&gt; %3 &amp;nbsp; &lt;b&gt;Schleife:&lt;/b&gt; %4</translation>
    </message>
    <message>
        <source>Reset safe state (therapist)</source>
        <translation>Sicheren Zustand zurücksetzen (Therapeut)</translation>
    </message>
    <message>
        <source>ReachStim — gaze screen</source>
        <translation>ReachStim – Blicksteuerungsbildschirm</translation>
    </message>
    <message>
        <source>Emergency stop (%1): stimulation off, brakes locked. Reset needs the therapist.</source>
        <translation>Not-Aus (%1): Stimulation aus, Bremsen blockiert. Zurücksetzen nur durch den Therapeuten.</translation>
    </message>
    <message>
        <source>No calibration loaded: %1</source>
        <translation>Keine Kalibrierung geladen: %1</translation>
    </message>
    <message>
        <source>Set-up from the patient&apos;s last good calibration (database).</source>
        <translation>Einrichtung aus der letzten gültigen Kalibrierung des Patienten (Datenbank).</translation>
    </message>
    <message>
        <source>4  Progress</source>
        <translation>4  Verlauf</translation>
    </message>
    <message>
        <source>%1 lost (%2): stimulation off, brakes locked. Reconnect it and restart ReachStim.</source>
        <translation>%1 getrennt (%2): Stimulation aus, Bremsen fest. Neu verbinden und ReachStim neu starten.</translation>
    </message>
    <message>
        <source>&amp;Training</source>
        <translation>&amp;Training</translation>
    </message>
    <message>
        <source>&amp;Fault drill…</source>
        <translation>&amp;Fehlerübung…</translation>
    </message>
    <message>
        <source>Break the virtual patient on purpose, to rehearse the safe stop.</source>
        <translation>Den virtuellen Patienten absichtlich stören, um den sicheren Halt zu üben.</translation>
    </message>
    <message>
        <source>Fault drills need the virtual patient; real devices cannot break on request.</source>
        <translation>Fehlerübungen brauchen den virtuellen Patienten; echte Geräte können nicht auf Wunsch ausfallen.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Fatigue:&lt;/b&gt; %1. Let the patient rest, or identify the shoulder again between trials (Set-up: shoulder step response).</source>
        <translation>&lt;b&gt;Ermüdung:&lt;/b&gt; %1. Den Patienten ausruhen lassen oder die Schulter zwischen den Durchgängen erneut identifizieren (Einrichtung: Sprungantwort der Schulter).</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::ProgressPanel</name>
    <message>
        <source>Reload</source>
        <translation>Neu laden</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>PDF report</source>
        <translation>PDF-Bericht</translation>
    </message>
    <message>
        <source>Cannot load the progress: %1</source>
        <translation>Der Verlauf kann nicht geladen werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s)</source>
        <translation>
            <numerusform>%n Sitzung</numerusform>
            <numerusform>%n Sitzungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Gespeichert: %1</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Export fehlgeschlagen: %1</translation>
    </message>
    <message numerus="yes">
        <source>Saved %1 (%n page(s))</source>
        <translation>
            <numerusform>Gespeichert: %1 (%n Seite)</numerusform>
            <numerusform>Gespeichert: %1 (%n Seiten)</numerusform>
        </translation>
    </message>
    <message>
        <source>PDF report failed: %1</source>
        <translation>PDF-Bericht fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Export progress</source>
        <translation>Verlauf exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation>Verlaufsbericht</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::ProgressTab</name>
    <message>
        <source>Session report (PDF)…</source>
        <translation>Sitzungsbericht (PDF)…</translation>
    </message>
    <message>
        <source>Patient, calibration summary, every trial&apos;s movements and plots of angles and charges.</source>
        <translation>Patient, Zusammenfassung der Kalibrierung, die Bewegungen jedes Versuchs und Verläufe der Winkel und Ladungen.</translation>
    </message>
    <message>
        <source>Not recording: there is no progress to show.</source>
        <translation>Keine Aufzeichnung: Es gibt keinen Verlauf anzuzeigen.</translation>
    </message>
    <message>
        <source>Choose the patient and start a session (header) to see the progress.</source>
        <translation>Wählen Sie den Patienten und beginnen Sie eine Sitzung (Kopfzeile), um den Verlauf zu sehen.</translation>
    </message>
    <message>
        <source>Patient %1: progress over the recorded sessions.</source>
        <translation>Patient %1: Verlauf über die aufgezeichneten Sitzungen.</translation>
    </message>
    <message>
        <source>Session report</source>
        <translation>Sitzungsbericht</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
    <message numerus="yes">
        <source>Session report written: %1 (%n page(s)).</source>
        <translation>
            <numerusform>Sitzungsbericht geschrieben: %1 (%n Seite).</numerusform>
            <numerusform>Sitzungsbericht geschrieben: %1 (%n Seiten).</numerusform>
        </translation>
    </message>
    <message>
        <source>Session report not written: %1</source>
        <translation>Sitzungsbericht nicht geschrieben: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::RecordingPanel</name>
    <message>
        <source>Patient and session…</source>
        <translation>Patient und Sitzung…</translation>
    </message>
    <message>
        <source>Stop at the end of this movement</source>
        <translation>Nach dieser Bewegung anhalten</translation>
    </message>
    <message>
        <source>Stop now</source>
        <translation>Sofort anhalten</translation>
    </message>
    <message>
        <source>The session was not started: %1</source>
        <translation>Die Sitzung wurde nicht gestartet: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::ResultsPanel</name>
    <message>
        <source>Folder…</source>
        <translation>Ordner…</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>Export folder</source>
        <translation>Exportordner</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportiert: %1</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Export fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Export folder: %1</source>
        <translation>Exportordner: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SessionDialog</name>
    <message>
        <source>Patient and session</source>
        <translation>Patient und Sitzung</translation>
    </message>
    <message>
        <source>pseudonymised code, e.g. P-0042 (no name)</source>
        <translation>pseudonymisierter Code, z. B. P-0042 (kein Name)</translation>
    </message>
    <message>
        <source>optional; stored when the patient is new</source>
        <translation>optional; wird bei neuen Patienten gespeichert</translation>
    </message>
    <message>
        <source>fit, spring setting, strap positions</source>
        <translation>Passform, Federeinstellung, Gurtpositionen</translation>
    </message>
    <message>
        <source>electrode sizes and placement</source>
        <translation>Elektrodengrößen und -platzierung</translation>
    </message>
    <message>
        <source>Patient code</source>
        <translation>Patientencode</translation>
    </message>
    <message>
        <source>Patient notes</source>
        <translation>Notizen zum Patienten</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation>Therapeut</translation>
    </message>
    <message>
        <source>Exoskeleton set-up</source>
        <translation>Einstellung des Exoskeletts</translation>
    </message>
    <message>
        <source>Electrode set-up</source>
        <translation>Elektrodenanordnung</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>Sitzung starten</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SessionRecords</name>
    <message>
        <source>no database file was chosen</source>
        <translation>es wurde keine Datenbankdatei gewählt</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SetupController</name>
    <message>
        <source>virtual patient %1 (%2)</source>
        <translation>virtueller Patient %1 (%2)</translation>
    </message>
    <message>
        <source>real time, 25 Hz</source>
        <translation>Echtzeit, 25 Hz</translation>
    </message>
    <message>
        <source>fast mode</source>
        <translation>Schnellmodus</translation>
    </message>
    <message>
        <source>The emergency stop is raised: reset it in the main window first.</source>
        <translation>Der Not-Aus ist ausgelöst: Setzen Sie ihn zuerst im Hauptfenster zurück.</translation>
    </message>
    <message>
        <source>%1 %2–%3 µC</source>
        <translation>%1 %2–%3 µC</translation>
    </message>
    <message>
        <source>Thresholds: %1</source>
        <translation>Schwellen: %1</translation>
    </message>
    <message>
        <source>Kinematics: RMS %1 cm over %2 poses; upper arm %3 cm, forearm %4 cm</source>
        <translation>Kinematik: RMS %1 cm über %2 Posen; Oberarm %3 cm, Unterarm %4 cm</translation>
    </message>
    <message>
        <source>Shoulder: fit %1 %, delay %2 samples, controller designed</source>
        <translation>Schulter: Anpassung %1 %, Totzeit %2 Abtastwerte, Regler entworfen</translation>
    </message>
    <message>
        <source>Rest and mouth taught</source>
        <translation>Ruhe- und Mundposition eingelernt</translation>
    </message>
    <message>
        <source>Bedside time %1 s (simulated), wall-clock %2 s</source>
        <translation>Zeit am Patientenbett %1 s (simuliert), reale Zeit %2 s</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SetupTab</name>
    <message>
        <source>Load an earlier set-up (calibration.json)…</source>
        <translation>Frühere Einrichtung laden (calibration.json)…</translation>
    </message>
    <message>
        <source>Run the set-up again</source>
        <translation>Einrichtung erneut durchführen</translation>
    </message>
    <message>
        <source>Stored as %1</source>
        <translation>Gespeichert als %1</translation>
    </message>
    <message>
        <source>The set-up was cancelled; the arm is held by the brakes.</source>
        <translation>Die Einrichtung wurde abgebrochen; die Bremsen halten den Arm.</translation>
    </message>
    <message>
        <source>Load calibration.json</source>
        <translation>calibration.json laden</translation>
    </message>
    <message>
        <source>Calibration (calibration.json *.json)</source>
        <translation>Kalibrierung (calibration.json *.json)</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>Geladen: %1</translation>
    </message>
    <message>
        <source>Could not load %1: %2</source>
        <translation>%1 konnte nicht geladen werden: %2</translation>
    </message>
    <message>
        <source>Set-up loaded from %1.</source>
        <translation>Einrichtung aus %1 geladen.</translation>
    </message>
    <message>
        <source>Use last good calibration</source>
        <translation>Letzte gültige Kalibrierung verwenden</translation>
    </message>
    <message>
        <source>Skip the wizard: the patient&apos;s newest calibration accepted in an earlier session</source>
        <translation>Assistenten überspringen: die neueste in einer früheren Sitzung übernommene Kalibrierung des Patienten</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SetupWizard</name>
    <message>
        <source>Set-up</source>
        <translation>Einrichtung</translation>
    </message>
    <message>
        <source>calibration.json was not written: %1</source>
        <translation>calibration.json wurde nicht geschrieben: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::TrialController</name>
    <message>
        <source>No trial yet.</source>
        <translation>Noch kein Durchgang.</translation>
    </message>
    <message>
        <source> — movement %1: %2</source>
        <translation> – Bewegung %1: %2</translation>
    </message>
    <message>
        <source> (paused: holds at the next question)</source>
        <translation> (pausiert: hält bei der nächsten Frage an)</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::TrialPanel</name>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>The virtual patient&apos;s user answers by itself</source>
        <translation>Der Anwender des virtuellen Patienten antwortet selbst</translation>
    </message>
    <message>
        <source>Task:</source>
        <translation>Aufgabe:</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Finishes the movement in progress, then holds at the next question with stimulation off and all brakes locked. Abort stops at once.</source>
        <translation>Beendet die laufende Bewegung und hält dann bei der nächsten Frage an, mit ausgeschalteter Stimulation und allen Bremsen blockiert. Abbrechen hält sofort an.</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stops the task at once: stimulation off, all brakes locked.</source>
        <translation>Hält die Aufgabe sofort an: Stimulation aus, alle Bremsen blockiert.</translation>
    </message>
    <message>
        <source>Pause holds at the next question (the running movement ends first); Abort stops at once.</source>
        <translation>Pause hält bei der nächsten Frage an (die laufende Bewegung wird zuerst beendet); Abbrechen hält sofort an.</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Jetzt</translation>
    </message>
    <message>
        <source>Step:</source>
        <translation>Schritt:</translation>
    </message>
    <message>
        <source>The user is asked to:</source>
        <translation>Der Anwender soll:</translation>
    </message>
    <message>
        <source>Answer for the user</source>
        <translation>Für den Anwender antworten</translation>
    </message>
    <message>
        <source>START</source>
        <translation>START</translation>
    </message>
    <message>
        <source>GO / confirm</source>
        <translation>WEITER / bestätigen</translation>
    </message>
    <message>
        <source>STOP / cancel</source>
        <translation>STOPP / abbrechen</translation>
    </message>
    <message>
        <source>Hand action done</source>
        <translation>Handbewegung erledigt</translation>
    </message>
    <message>
        <source>Open the gaze screen</source>
        <translation>Blicksteuerungsbildschirm öffnen</translation>
    </message>
    <message>
        <source>Paused: the trial holds at the next question.</source>
        <translation>Pausiert: Der Durchgang hält bei der nächsten Frage an.</translation>
    </message>
    <message>
        <source>Resumed.</source>
        <translation>Fortgesetzt.</translation>
    </message>
    <message>
        <source>Trial aborted: stimulation off, brakes locked.</source>
        <translation>Durchgang abgebrochen: Stimulation aus, Bremsen blockiert.</translation>
    </message>
    <message>
        <source>Trial started: %1.</source>
        <translation>Durchgang gestartet: %1.</translation>
    </message>
    <message>
        <source>Not started: %1</source>
        <translation>Nicht gestartet: %1</translation>
    </message>
    <message>
        <source>Set-up ready (calibration RMS %1 cm, shoulder fit %2 %).</source>
        <translation>Einrichtung bereit (Kalibrierung RMS %1 cm, Schulteranpassung %2 %).</translation>
    </message>
    <message>
        <source>No set-up yet: run the set-up wizard or load a calibration.json.</source>
        <translation>Noch keine Einrichtung: Führen Sie den Einrichtungsassistenten aus oder laden Sie eine calibration.json.</translation>
    </message>
    <message>
        <source>Not started: no task %1.</source>
        <translation>Nicht gestartet: keine Aufgabe %1.</translation>
    </message>
</context>
<context>
    <name>reachstim::plots::MonitorView</name>
    <message>
        <source>shoulder flexion θu</source>
        <translation>Schulterflexion θu</translation>
    </message>
    <message>
        <source>shoulder rotation φu</source>
        <translation>Schulterrotation φu</translation>
    </message>
    <message>
        <source>elbow θf</source>
        <translation>Ellbogen θf</translation>
    </message>
    <message>
        <source>θu</source>
        <translation>θu</translation>
    </message>
    <message>
        <source>φu</source>
        <translation>φu</translation>
    </message>
    <message>
        <source>θf</source>
        <translation>θf</translation>
    </message>
    <message>
        <source>biceps</source>
        <translation>Bizeps</translation>
    </message>
    <message>
        <source>deltoid ant.</source>
        <translation>Deltoideus ant.</translation>
    </message>
    <message>
        <source>deltoid post.</source>
        <translation>Deltoideus post.</translation>
    </message>
    <message>
        <source>deltoid med.</source>
        <translation>Deltoideus med.</translation>
    </message>
    <message>
        <source>time (min:s)</source>
        <translation>Zeit (min:s)</translation>
    </message>
    <message>
        <source>angle (deg)</source>
        <translation>Winkel (Grad)</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>charge (norm.)</source>
        <translation>Ladung (norm.)</translation>
    </message>
    <message>
        <source>brakes
up = locked</source>
        <translation>Bremsen
oben = fest</translation>
    </message>
</context>
<context>
    <name>reachstim::plots::ProgressView</name>
    <message>
        <source>positioning error (cm)</source>
        <translation>Positionierfehler (cm)</translation>
    </message>
    <message>
        <source>task time (s)</source>
        <translation>Aufgabenzeit (s)</translation>
    </message>
    <message>
        <source>stimulation (% of range)</source>
        <translation>Stimulation (% des Bereichs)</translation>
    </message>
    <message>
        <source>via exoskeleton</source>
        <translation>über Exoskelett</translation>
    </message>
    <message>
        <source>via tracker</source>
        <translation>über Tracker</translation>
    </message>
    <message>
        <source>active time per trial</source>
        <translation>aktive Zeit je Durchgang</translation>
    </message>
    <message>
        <source>mean charge in the calibrated range</source>
        <translation>mittlere Ladung im kalibrierten Bereich</translation>
    </message>
    <message>
        <source>Progress over sessions</source>
        <translation>Verlauf über die Sitzungen</translation>
    </message>
    <message>
        <source>Progress over sessions: patient %1</source>
        <translation>Verlauf über die Sitzungen: Patient %1</translation>
    </message>
</context>
<context>
    <name>reachstim::reports::ReportText</name>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation>Gelenkwinkel</translation>
    </message>
    <message>
        <source>time s</source>
        <translation>Zeit s</translation>
    </message>
    <message>
        <source>angle deg</source>
        <translation>Winkel Grad</translation>
    </message>
    <message>
        <source>Pulse charges</source>
        <translation>Pulsladungen</translation>
    </message>
    <message>
        <source>charge uC</source>
        <translation>Ladung uC</translation>
    </message>
    <message>
        <source>ReachStim session %1, patient %2</source>
        <translation>ReachStim-Sitzung %1, Patient %2</translation>
    </message>
    <message>
        <source>Patient and session</source>
        <translation>Patient und Sitzung</translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation>Patient: %1</translation>
    </message>
    <message>
        <source>Session: %1 on %2</source>
        <translation>Sitzung: %1 am %2</translation>
    </message>
    <message>
        <source>Therapist: %1</source>
        <translation>Therapeut: %1</translation>
    </message>
    <message>
        <source>Exoskeleton: %1</source>
        <translation>Exoskelett: %1</translation>
    </message>
    <message>
        <source>Electrodes: %1</source>
        <translation>Elektroden: %1</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>Notizen: %1</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>No calibration stored with this session.</source>
        <translation>Zu dieser Sitzung ist keine Kalibrierung gespeichert.</translation>
    </message>
    <message>
        <source>%1 (format %2, %3, %4)</source>
        <translation>%1 (Format %2, %3, %4)</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>übernommen</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>abgelehnt</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Durchgänge</translation>
    </message>
    <message>
        <source>trial</source>
        <translation>Durchgang</translation>
    </message>
    <message>
        <source>task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>duration s</source>
        <translation>Dauer s</translation>
    </message>
    <message>
        <source>movements</source>
        <translation>Bewegungen</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>verloren</translation>
    </message>
    <message>
        <source>No trial recorded in this session.</source>
        <translation>In dieser Sitzung wurde kein Durchgang aufgezeichnet.</translation>
    </message>
    <message>
        <source>Trial %1: %2 (%3)</source>
        <translation>Durchgang %1: %2 (%3)</translation>
    </message>
    <message>
        <source>movement</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>error exo cm</source>
        <translation>Fehler Exo cm</translation>
    </message>
    <message>
        <source>error tracker cm</source>
        <translation>Fehler Tracker cm</translation>
    </message>
    <message>
        <source>slips</source>
        <translation>Bremsschlupf</translation>
    </message>
    <message>
        <source>No movement finished.</source>
        <translation>Keine Bewegung abgeschlossen.</translation>
    </message>
    <message>
        <source>page %1</source>
        <translation>Seite %1</translation>
    </message>
    <message>
        <source>%1, printed %2</source>
        <translation>%1, gedruckt %2</translation>
    </message>
    <message>
        <source>ReachStim progress, patient %1</source>
        <translation>ReachStim-Verlauf, Patient %1</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>No session stored for this patient.</source>
        <translation>Für diesen Patienten ist keine Sitzung gespeichert.</translation>
    </message>
    <message>
        <source>Sessions: %1, from %2 to %3</source>
        <translation>Sitzungen: %1, vom %2 bis %3</translation>
    </message>
    <message>
        <source>Figures over the completed trials of each session.</source>
        <translation>Kennzahlen über die abgeschlossenen Durchgänge jeder Sitzung.</translation>
    </message>
    <message>
        <source>Task time: summed active controller time of a trial, mean over trials.</source>
        <translation>Aufgabenzeit: summierte aktive Reglerzeit eines Durchgangs, gemittelt über die Durchgänge.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>trials</source>
        <translation>Durchgänge</translation>
    </message>
    <message>
        <source>level %</source>
        <translation>Niveau %</translation>
    </message>
    <message>
        <source>Progress over sessions</source>
        <translation>Verlauf über die Sitzungen</translation>
    </message>
    <message>
        <source>days since %1</source>
        <translation>Tage seit %1</translation>
    </message>
    <message>
        <source>Positioning error</source>
        <translation>Positionierfehler</translation>
    </message>
    <message>
        <source>error cm</source>
        <translation>Fehler cm</translation>
    </message>
    <message>
        <source>via exoskeleton</source>
        <translation>über Exoskelett</translation>
    </message>
    <message>
        <source>via tracker</source>
        <translation>über Tracker</translation>
    </message>
    <message>
        <source>Task time</source>
        <translation>Aufgabenzeit</translation>
    </message>
    <message>
        <source>active time per trial</source>
        <translation>aktive Zeit je Durchgang</translation>
    </message>
    <message>
        <source>Stimulation needed</source>
        <translation>Benötigte Stimulation</translation>
    </message>
    <message>
        <source>level % of range</source>
        <translation>Niveau % des Bereichs</translation>
    </message>
    <message>
        <source>mean charge in the calibrated range</source>
        <translation>mittlere Ladung im kalibrierten Bereich</translation>
    </message>
    <message>
        <source>Positioning error: mean distance between reached and target hand position, per movement.</source>
        <translation>Positionierfehler: mittlerer Abstand zwischen erreichter und Ziel-Handposition, je Bewegung.</translation>
    </message>
    <message>
        <source>Stimulation level: mean pulse charge during the movements, in percent of the</source>
        <translation>Stimulationsniveau: mittlere Pulsladung während der Bewegungen, in Prozent des</translation>
    </message>
    <message>
        <source>    muscle&apos;s calibrated range (0 = motor threshold, 100 = tolerance limit).</source>
        <translation>    kalibrierten Bereichs jedes Muskels (0 = motorische Schwelle, 100 = Toleranzgrenze).</translation>
    </message>
    <message>
        <source>Dose: pulse charge times 0.04 s, summed over the muscles and samples of a movement.</source>
        <translation>Dosis: Pulsladung mal 0,04 s, summiert über die Muskeln und Abtastwerte einer Bewegung.</translation>
    </message>
    <message>
        <source>done</source>
        <translation>erledigt</translation>
    </message>
    <message>
        <source>exo cm</source>
        <translation>Exo cm</translation>
    </message>
    <message>
        <source>tracker cm</source>
        <translation>Tracker cm</translation>
    </message>
    <message>
        <source>dose uC*s</source>
        <translation>Dosis uC*s</translation>
    </message>
    <message>
        <source>Arm: upper arm %1 cm, forearm %2 cm, forearm link rotation %3 deg</source>
        <translation>Arm: Oberarm %1 cm, Unterarm %2 cm, Drehung des Unterarmglieds %3 Grad</translation>
    </message>
    <message>
        <source>Kinematic calibration: RMS %1 cm over the poses</source>
        <translation>Kinematische Kalibrierung: RMS %1 cm über die Posen</translation>
    </message>
    <message>
        <source>Shoulder model: dead time %1 samples (%2 ms), fit %3 %</source>
        <translation>Schultermodell: Totzeit %1 Abtastwerte (%2 ms), Anpassung %3 %</translation>
    </message>
    <message>
        <source>%1: threshold %2 uC, maximum %3 uC</source>
        <translation>%1: Schwelle %2 uC, Maximum %3 uC</translation>
    </message>
    <message>
        <source>Rest pose (deg): %1</source>
        <translation>Ruheposition (Grad): %1</translation>
    </message>
    <message>
        <source>Mouth pose (deg): %1</source>
        <translation>Mundposition (Grad): %1</translation>
    </message>
    <message>
        <source>Set-up time: %1 s</source>
        <translation>Dauer der Einrichtung: %1 s</translation>
    </message>
    <message>
        <source>(its values are in the appendix)</source>
        <translation>(seine Werte stehen im Anhang)</translation>
    </message>
    <message>
        <source>Appendix: calibration values</source>
        <translation>Anhang: Kalibrierwerte</translation>
    </message>
    <message>
        <source>Task success: %1</source>
        <translation>Aufgabe erfolgreich: %1</translation>
    </message>
    <message>
        <source>no: the trial did not complete (%1)</source>
        <translation>nein: der Durchgang wurde nicht abgeschlossen (%1)</translation>
    </message>
    <message>
        <source>no: no movement finished</source>
        <translation>nein: keine Bewegung wurde beendet</translation>
    </message>
    <message>
        <source>no: movement %1 (%2) ended without a valid tracker reading</source>
        <translation>nein: Bewegung %1 (%2) endete ohne gültige Tracker-Messung</translation>
    </message>
    <message>
        <source>no: movement %1 (%2) ended %3 cm from its target via the tracker (%4 of %5 movements beyond 3 cm)</source>
        <translation>nein: Bewegung %1 (%2) endete laut Tracker %3 cm vom Ziel entfernt (%4 von %5 Bewegungen über 3 cm)</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PlacementControl</name>
    <message>
        <source>Release brakes for placement</source>
        <translation>Bremsen zum Positionieren lösen</translation>
    </message>
    <message>
        <source>Lock brakes (arm placed)</source>
        <translation>Bremsen feststellen (Arm platziert)</translation>
    </message>
    <message>
        <source>Brakes locked (safety stop).</source>
        <translation>Bremsen fest (Sicherheitsstopp).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Brakes released:&lt;/b&gt; move the arm by hand. They lock again in %1 s, or press Lock.</source>
        <translation>&lt;b&gt;Bremsen gelöst:&lt;/b&gt; den Arm von Hand bewegen. Sie werden in %1 s wieder fest, oder Feststellen drücken.</translation>
    </message>
    <message>
        <source>Brakes locked again after the time-out: release them again to go on.</source>
        <translation>Bremsen nach Ablauf der Zeit wieder fest: zum Weitermachen erneut lösen.</translation>
    </message>
    <message>
        <source>Brakes locked.</source>
        <translation>Bremsen fest.</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PoseCoverageView</name>
    <message>
        <source>from above</source>
        <translation>von oben</translation>
    </message>
    <message>
        <source>from the side</source>
        <translation>von der Seite</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PosePage</name>
    <message>
        <source>to do</source>
        <translation>offen</translation>
    </message>
    <message>
        <source>recording…</source>
        <translation>wird aufgezeichnet…</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>aufgezeichnet</translation>
    </message>
    <message>
        <source>failed: redo</source>
        <translation>fehlgeschlagen: wiederholen</translation>
    </message>
    <message>
        <source>Kinematic calibration</source>
        <translation>Kinematische Kalibrierung</translation>
    </message>
    <message>
        <source>θu</source>
        <translation>θu</translation>
    </message>
    <message>
        <source>φu</source>
        <translation>φu</translation>
    </message>
    <message>
        <source>θf</source>
        <translation>θf</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Move the arm there (simulated hands)</source>
        <translation>Arm dorthin bewegen (simulierte Hände)</translation>
    </message>
    <message>
        <source>Record pose</source>
        <translation>Pose aufzeichnen</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Redo pose %1</source>
        <translation>Pose %1 wiederholen</translation>
    </message>
    <message>
        <source>Record pose %1</source>
        <translation>Pose %1 aufzeichnen</translation>
    </message>
    <message>
        <source>Safety stop: every brake is locked. Reset in the main window.</source>
        <translation>Sicherheitsstopp: Alle Bremsen sind blockiert. Zurücksetzen im Hauptfenster.</translation>
    </message>
    <message>
        <source>Recording pose %1: hold the arm still…</source>
        <translation>Pose %1 wird aufgezeichnet: Arm ruhig halten…</translation>
    </message>
    <message>
        <source>Next: pose %1 of %2 — shoulder elevation %3°, rotation %4°, elbow %5°.</source>
        <translation>Nächste: Pose %1 von %2 – Schulterelevation %3°, Rotation %4°, Ellbogen %5°.</translation>
    </message>
    <message>
        <source>Fit refused: %1</source>
        <translation>Anpassung abgelehnt: %1</translation>
    </message>
    <message>
        <source>Fit: RMS %1 cm%2 — upper arm %3 cm, forearm %4 cm, humeral rotation %5°.</source>
        <translation>Anpassung: RMS %1 cm%2 – Oberarm %3 cm, Unterarm %4 cm, Humerusrotation %5°.</translation>
    </message>
    <message>
        <source> (above %1 cm: check the tracker and redo the worst poses)</source>
        <translation> (über %1 cm: Tracker prüfen und die schlechtesten Posen wiederholen)</translation>
    </message>
    <message>
        <source>The fit runs once every pose is recorded.</source>
        <translation>Die Anpassung läuft, sobald alle Posen aufgezeichnet sind.</translation>
    </message>
    <message>
        <source>Kinematic calibration: RMS %1 cm over %2 poses</source>
        <translation>Kinematische Kalibrierung: RMS %1 cm über %2 Posen</translation>
    </message>
    <message>
        <source>Kinematic calibration: not complete</source>
        <translation>Kinematische Kalibrierung: nicht abgeschlossen</translation>
    </message>
    <message>
        <source>brakes cannot hold it: hold it and redo</source>
        <translation>Bremsen halten ihn nicht: halten und wiederholen</translation>
    </message>
    <message>
        <source>Place the unlocked arm at each suggested pose, then let go: the brakes hold it while it records, with the arm&apos;s weight resting in the shells as in use. Twelve poses fit the arm lengths and the camera&apos;s position (nine parameters).</source>
        <translation>Bringen Sie den entriegelten Arm in jede vorgeschlagene Pose und lassen Sie dann los: Die Bremsen halten ihn während der Aufnahme, und das Gewicht des Arms ruht wie im Gebrauch in den Schalen. Zwölf Posen bestimmen die Armlängen und die Position der Kamera (neun Parameter).</translation>
    </message>
    <message>
        <source>Recording pose %1: hands off, the brakes hold the arm…</source>
        <translation>Pose %1 wird aufgenommen: Hände weg, die Bremsen halten den Arm…</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PreflightPage</name>
    <message>
        <source>Before the set-up</source>
        <translation>Vor der Einrichtung</translation>
    </message>
    <message>
        <source>The exoskeleton is strapped on, the electrodes are on biceps and anterior, medial and posterior deltoid, the camera sees the hand marker.</source>
        <translation>Das Exoskelett ist angelegt, die Elektroden sitzen auf Bizeps sowie vorderem, mittlerem und hinterem Deltoideus, die Kamera sieht den Handmarker.</translation>
    </message>
    <message>
        <source>Backend: %1.</source>
        <translation>Backend: %1.</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keines</translation>
    </message>
    <message>
        <source>Preflight: no problems found. Next starts the threshold search.</source>
        <translation>Vorabprüfung: keine Probleme gefunden. Weiter startet die Schwellensuche.</translation>
    </message>
    <message>
        <source>Preflight found problems; fix them first:&lt;ul&gt;&lt;li&gt;%1&lt;/li&gt;&lt;/ul&gt;</source>
        <translation>Die Vorabprüfung hat Probleme gefunden; beheben Sie diese zuerst:&lt;ul&gt;&lt;li&gt;%1&lt;/li&gt;&lt;/ul&gt;</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::ShoulderPage</name>
    <message>
        <source>Shoulder identification</source>
        <translation>Identifikation der Schulter</translation>
    </message>
    <message>
        <source>The medial deltoid steps from 20 % to 80 % of its range with the elevation brake released. The identified model&apos;s response is drawn over the recording; the controller is designed from it.</source>
        <translation>Der mittlere Deltoideus wird bei gelöster Elevationsbremse sprunghaft von 20 % auf 80 % seines Bereichs stimuliert. Die Antwort des identifizierten Modells wird über die Aufzeichnung gezeichnet; daraus wird der Regler entworfen.</translation>
    </message>
    <message>
        <source>measured θu</source>
        <translation>θu gemessen</translation>
    </message>
    <message>
        <source>identified model</source>
        <translation>identifiziertes Modell</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>shoulder elevation (°)</source>
        <translation>Schulterelevation (°)</translation>
    </message>
    <message>
        <source>Move the arm to the rest pose (simulated hands)</source>
        <translation>Arm in die Ruheposition bewegen (simulierte Hände)</translation>
    </message>
    <message>
        <source>Record step response</source>
        <translation>Sprungantwort aufzeichnen</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Accept model and controller</source>
        <translation>Modell und Regler übernehmen</translation>
    </message>
    <message>
        <source>Record again</source>
        <translation>Erneut aufzeichnen</translation>
    </message>
    <message>
        <source>Safety stop: stimulation is off and every brake is locked. Reset in the main window.</source>
        <translation>Sicherheitsstopp: Die Stimulation ist aus und alle Bremsen sind blockiert. Zurücksetzen im Hauptfenster.</translation>
    </message>
    <message>
        <source>Recording: charge %1 → %2 µC…</source>
        <translation>Aufzeichnung: Ladung %1 → %2 µC…</translation>
    </message>
    <message>
        <source>Identification failed: %1. Record again.</source>
        <translation>Identifikation fehlgeschlagen: %1. Erneut aufzeichnen.</translation>
    </message>
    <message>
        <source>Fit %1 %, delay %2 samples (%3 ms); b0 = %4 rad/µC, a1 = %5, a2 = %6.%7</source>
        <translation>Anpassung %1 %, Totzeit %2 Abtastwerte (%3 ms); b0 = %4 rad/µC, a1 = %5, a2 = %6.%7</translation>
    </message>
    <message>
        <source> Accepted.</source>
        <translation> Übernommen.</translation>
    </message>
    <message>
        <source>Place the arm at rest, then record the step response.</source>
        <translation>Bringen Sie den Arm in Ruheposition und zeichnen Sie dann die Sprungantwort auf.</translation>
    </message>
    <message>
        <source>%1 %2 %3i</source>
        <translation>%1 %2 %3i</translation>
    </message>
    <message>
        <source>Closed-loop poles (z): %1, and %2 at the origin</source>
        <translation>Pole des geschlossenen Regelkreises (z): %1, und %2 im Ursprung</translation>
    </message>
    <message>
        <source>Shoulder model: fit %1 %, delay %2 samples</source>
        <translation>Schultermodell: Anpassung %1 %, Totzeit %2 Abtastwerte</translation>
    </message>
    <message>
        <source>Shoulder model: not accepted</source>
        <translation>Schultermodell: nicht übernommen</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::SummaryPage</name>
    <message>
        <source>Set-up complete</source>
        <translation>Einrichtung abgeschlossen</translation>
    </message>
    <message>
        <source>These results are used by every trial of this session.</source>
        <translation>Diese Ergebnisse gelten für alle Durchgänge dieser Sitzung.</translation>
    </message>
    <message>
        <source>Stored as %1</source>
        <translation>Gespeichert als %1</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::TeachInPage</name>
    <message>
        <source>Teach-in</source>
        <translation>Posen einlernen</translation>
    </message>
    <message>
        <source>Put the arm where the hand reaches the mouth, and where it rests on the table; each is recorded with the brakes holding the arm.</source>
        <translation>Bringen Sie den Arm dorthin, wo die Hand den Mund erreicht, und dorthin, wo er auf dem Tisch ruht; jede Position wird aufgezeichnet, während die Bremsen den Arm halten.</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>Ruhe</translation>
    </message>
    <message>
        <source>mouth</source>
        <translation>Mund</translation>
    </message>
    <message>
        <source>Move the arm to the %1 pose (simulated hands)</source>
        <translation>Arm in die Position „%1“ bewegen (simulierte Hände)</translation>
    </message>
    <message>
        <source>Teach %1 here</source>
        <translation>„%1“ hier einlernen</translation>
    </message>
    <message>
        <source>recording…</source>
        <translation>wird aufgezeichnet…</translation>
    </message>
    <message>
        <source>θu %1°, φu %2°, θf %3°</source>
        <translation>θu %1°, φu %2°, θf %3°</translation>
    </message>
    <message>
        <source>not taught</source>
        <translation>nicht eingelernt</translation>
    </message>
    <message>
        <source>Rest and mouth poses taught</source>
        <translation>Ruhe- und Mundposition eingelernt</translation>
    </message>
    <message>
        <source>Teach-in: not complete</source>
        <translation>Einlernen: nicht abgeschlossen</translation>
    </message>
    <message>
        <source>Not taught: %1</source>
        <translation>Nicht eingelernt: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::ThresholdPage</name>
    <message>
        <source>Biceps</source>
        <translation>Bizeps</translation>
    </message>
    <message>
        <source>Deltoid, anterior</source>
        <translation>Deltoideus, anterior</translation>
    </message>
    <message>
        <source>Deltoid, posterior</source>
        <translation>Deltoideus, posterior</translation>
    </message>
    <message>
        <source>Deltoid, medial</source>
        <translation>Deltoideus, medial</translation>
    </message>
    <message>
        <source>elbow flexion</source>
        <translation>Ellbogenflexion</translation>
    </message>
    <message>
        <source>rotation inwards</source>
        <translation>Innenrotation</translation>
    </message>
    <message>
        <source>rotation outwards</source>
        <translation>Außenrotation</translation>
    </message>
    <message>
        <source>shoulder elevation</source>
        <translation>Schulterelevation</translation>
    </message>
    <message>
        <source>%1 µC</source>
        <translation>%1 µC</translation>
    </message>
    <message>
        <source>Stimulation thresholds</source>
        <translation>Stimulationsschwellen</translation>
    </message>
    <message>
        <source>For each muscle: place the arm, start the slow ramp, press &quot;Motion visible&quot; at the first visible contraction and &quot;Maximum tolerated&quot; when the patient says it is enough.</source>
        <translation>Für jeden Muskel: Arm positionieren, langsame Rampe starten, bei der ersten sichtbaren Kontraktion „Bewegung sichtbar“ drücken und „Maximum toleriert“, wenn der Patient sagt, dass es genug ist.</translation>
    </message>
    <message>
        <source>Muscle</source>
        <translation>Muskel</translation>
    </message>
    <message>
        <source>Moves</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>Onset</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Maximum</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>%v / 400 (0.1 µC)</source>
        <translation>%v / 400 (0,1 µC)</translation>
    </message>
    <message>
        <source>Charge:</source>
        <translation>Ladung:</translation>
    </message>
    <message>
        <source>Move the arm into position (simulated hands)</source>
        <translation>Arm in Position bringen (simulierte Hände)</translation>
    </message>
    <message>
        <source>Start ramp</source>
        <translation>Rampe starten</translation>
    </message>
    <message>
        <source>Motion visible</source>
        <translation>Bewegung sichtbar</translation>
    </message>
    <message>
        <source>Maximum tolerated</source>
        <translation>Maximum toleriert</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>no stimulation</source>
        <translation>keine Stimulation</translation>
    </message>
    <message>
        <source>Joint moved %1° in the muscle&apos;s direction</source>
        <translation>Gelenk hat sich um %1° in Richtung des Muskels bewegt</translation>
    </message>
    <message>
        <source>The patient says: &quot;That is enough.&quot;</source>
        <translation>Der Patient sagt: „Das reicht.“</translation>
    </message>
    <message>
        <source>Safety stop: stimulation is off and every brake is locked. Reset in the main window.</source>
        <translation>Sicherheitsstopp: Die Stimulation ist aus und alle Bremsen sind blockiert. Zurücksetzen im Hauptfenster.</translation>
    </message>
    <message>
        <source>The therapist is moving the arm…</source>
        <translation>Der Therapeut bewegt den Arm…</translation>
    </message>
    <message>
        <source>The search limit is reached: press &quot;Maximum tolerated&quot; or Stop.</source>
        <translation>Die Suchgrenze ist erreicht: „Maximum toleriert“ oder Stopp drücken.</translation>
    </message>
    <message>
        <source>All muscles done. Redo one by selecting it, or go on.</source>
        <translation>Alle Muskeln erledigt. Zum Wiederholen einen auswählen oder weitermachen.</translation>
    </message>
    <message>
        <source>Selected: %1.</source>
        <translation>Ausgewählt: %1.</translation>
    </message>
    <message>
        <source>Thresholds: not complete</source>
        <translation>Schwellen: nicht abgeschlossen</translation>
    </message>
    <message>
        <source>%1 %2–%3 µC</source>
        <translation>%1 %2–%3 µC</translation>
    </message>
    <message>
        <source>Thresholds: %1</source>
        <translation>Schwellen: %1</translation>
    </message>
    <message>
        <source>%1; the muscle visibly contracts.</source>
        <translation>%1; der Muskel kontrahiert sichtbar.</translation>
    </message>
    <message>
        <source>%1 (brake)</source>
        <translation>%1 (Bremse)</translation>
    </message>
    <message>
        <source>The contraction is seen: the brake holds the joint while the ramp goes on to the maximum tolerated charge.</source>
        <translation>Die Kontraktion ist sichtbar: die Bremse hält das Gelenk, während die Rampe bis zur maximal tolerierten Ladung weiterläuft.</translation>
    </message>
    <message>
        <source>The ramp ended where the muscle began to push the joint through its locked brake: that charge is its maximum (marked &quot;brake&quot;).</source>
        <translation>Die Rampe endete, wo der Muskel das Gelenk durch seine feste Bremse zu drücken begann: diese Ladung ist sein Maximum (markiert mit „Bremse“).</translation>
    </message>
</context>
</TS>

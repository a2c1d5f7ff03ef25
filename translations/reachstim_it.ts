<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT" sourcelanguage="en">
<context>
    <name>Cli</name>
    <message>
        <source>poses, header theta_u,phi_u,theta_f,x_k,y_k,z_k (rad; tracker&apos;s hand position, m)</source>
        <translation>pose, intestazione theta_u,phi_u,theta_f,x_k,y_k,z_k (rad; posizione della mano dal tracker, m)</translation>
    </message>
    <message>
        <source>print these options and exit</source>
        <translation>mostra queste opzioni ed esce</translation>
    </message>
    <message>
        <source>usage: reachstim-cli %1</source>
        <translation>uso: reachstim-cli %1</translation>
    </message>
    <message>
        <source>arguments:</source>
        <translation>argomenti:</translation>
    </message>
    <message>
        <source>options:</source>
        <translation>opzioni:</translation>
    </message>
    <message>
        <source>list the commands</source>
        <translation>elenca i comandi</translation>
    </message>
    <message>
        <source>ARX model (eq. 7) by instrumental variables</source>
        <translation>modello ARX (eq. 7) con variabili strumentali</translation>
    </message>
    <message>
        <source>pole-placement RST design</source>
        <translation>progetto RST per assegnazione dei poli</translation>
    </message>
    <message>
        <source>hand position (m) for angles (rad)</source>
        <translation>posizione della mano (m) per angoli (rad)</translation>
    </message>
    <message>
        <source>angles (rad) for a hand position (m)</source>
        <translation>angoli (rad) per una posizione della mano (m)</translation>
    </message>
    <message>
        <source>9-parameter kinematic calibration</source>
        <translation>calibrazione cinematica a 9 parametri</translation>
    </message>
    <message>
        <source>headless trials on a virtual patient, with their report files</source>
        <translation>prove senza interfaccia su un paziente virtuale, con i loro file di rapporto</translation>
    </message>
    <message>
        <source>S1-S5 x 5 trials, Tables 2-4</source>
        <translation>S1-S5 x 5 prove, tabelle 2-4</translation>
    </message>
    <message>
        <source>stored trial(s) as report files</source>
        <translation>prove salvate come file di rapporto</translation>
    </message>
    <message>
        <source>schema version and integrity of a database (exit 1 if damaged)</source>
        <translation>versione dello schema e integrità di un database (codice di uscita 1 se danneggiato)</translation>
    </message>
    <message>
        <source>PDF session report (tables, angle/charge plots)</source>
        <translation>rapporto PDF della seduta (tabelle, grafici di angoli e cariche)</translation>
    </message>
    <message>
        <source>progress.csv and progress.pdf across sessions</source>
        <translation>progress.csv e progress.pdf attraverso le sedute</translation>
    </message>
    <message>
        <source>the action: check the file (the only one)</source>
        <translation>l&apos;azione: controllare il file (l&apos;unica)</translation>
    </message>
    <message>
        <source>the database file, opened read-only</source>
        <translation>il file di database, aperto in sola lettura</translation>
    </message>
    <message>
        <source>ARX numerator coefficient (identify&apos;s b0)</source>
        <translation>coefficiente del numeratore ARX (b0 di identify)</translation>
    </message>
    <message>
        <source>ARX denominator coefficient (identify&apos;s a1)</source>
        <translation>coefficiente del denominatore ARX (a1 di identify)</translation>
    </message>
    <message>
        <source>ARX denominator coefficient (identify&apos;s a2)</source>
        <translation>coefficiente del denominatore ARX (a2 di identify)</translation>
    </message>
    <message>
        <source>10-90 % rise time of the pole pair A_cl1 (s)</source>
        <translation>tempo di salita 10-90 % della coppia di poli A_cl1 (s)</translation>
    </message>
    <message>
        <source>damping factor of A_cl1</source>
        <translation>fattore di smorzamento di A_cl1</translation>
    </message>
    <message>
        <source>10-90 % rise time of the pole pair A_cl2, the anti-windup observer (s)</source>
        <translation>tempo di salita 10-90 % della coppia di poli A_cl2, l&apos;osservatore anti-windup (s)</translation>
    </message>
    <message>
        <source>damping factor of A_cl2</source>
        <translation>fattore di smorzamento di A_cl2</translation>
    </message>
    <message>
        <source>%1 (default %2)</source>
        <translation>%1 (predefinito %2)</translation>
    </message>
    <message>
        <source>dead time in samples, 1 to %1 (default %2)</source>
        <translation>ritardo in campioni, da 1 a %1 (predefinito %2)</translation>
    </message>
    <message>
        <source>the database file</source>
        <translation>il file di database</translation>
    </message>
    <message>
        <source>the trial to export: the newest, or its id</source>
        <translation>la prova da esportare: la più recente, o il suo id</translation>
    </message>
    <message>
        <source>instead of --trial: all trials of this session</source>
        <translation>invece di --trial: tutte le prove di questa seduta</translation>
    </message>
    <message>
        <source>folder for the report files</source>
        <translation>cartella per i file di rapporto</translation>
    </message>
    <message>
        <source>kinematic parameters (the JSON calibrate prints)</source>
        <translation>parametri cinematici (il JSON che calibrate stampa)</translation>
    </message>
    <message>
        <source>exoskeleton angles theta_u, phi_u, theta_f (rad)</source>
        <translation>angoli dell&apos;esoscheletro theta_u, phi_u, theta_f (rad)</translation>
    </message>
    <message>
        <source>step response, header charge_uC,theta_u_rad, one row per 40 ms sample</source>
        <translation>risposta al gradino, intestazione charge_uC,theta_u_rad, una riga per campione di 40 ms</translation>
    </message>
    <message>
        <source>hand position in the global frame (m)</source>
        <translation>posizione della mano nel sistema di riferimento globale (m)</translation>
    </message>
    <message>
        <source>usage: reachstim-cli &lt;command&gt; [options]</source>
        <translation>uso: reachstim-cli &lt;comando&gt; [opzioni]</translation>
    </message>
    <message>
        <source>commands:</source>
        <translation>comandi:</translation>
    </message>
    <message>
        <source>the patient&apos;s (pseudonymised) code</source>
        <translation>il codice (pseudonimizzato) del paziente</translation>
    </message>
    <message>
        <source>folder for progress.csv and progress.pdf</source>
        <translation>cartella per progress.csv e progress.pdf</translation>
    </message>
    <message>
        <source>the session&apos;s id, or the newest session that holds a trial</source>
        <translation>l&apos;id della seduta, o la seduta più recente che contiene una prova</translation>
    </message>
    <message>
        <source>the PDF file to write</source>
        <translation>il file PDF da scrivere</translation>
    </message>
    <message>
        <source>the paper&apos;s controller, without the brake-slip correction</source>
        <translation>il controllore dell&apos;articolo, senza la correzione dello slittamento dei freni</translation>
    </message>
    <message>
        <source>trials per subject, 1 to 100 (default 5)</source>
        <translation>prove per soggetto, da 1 a 100 (predefinito 5)</translation>
    </message>
    <message>
        <source>seed of the virtual patients, a non-negative whole number (default 1)</source>
        <translation>seme (seed) dei pazienti virtuali, un numero intero non negativo (predefinito 1)</translation>
    </message>
    <message>
        <source>the task (resources/tasks/; default drinking)</source>
        <translation>l&apos;attività (resources/tasks/; predefinita drinking)</translation>
    </message>
    <message>
        <source>the virtual patient (default S1)</source>
        <translation>il paziente virtuale (predefinito S1)</translation>
    </message>
    <message>
        <source>drinking (default), alarm_button, touch_body_spot, move_object or return_to_rest</source>
        <translation>drinking (predefinita), alarm_button, touch_body_spot, move_object o return_to_rest</translation>
    </message>
    <message>
        <source>trials, 1 to 100 (default 1)</source>
        <translation>prove, da 1 a 100 (predefinito 1)</translation>
    </message>
    <message>
        <source>seed of the virtual patient, a non-negative whole number (default 1)</source>
        <translation>seme (seed) del paziente virtuale, un numero intero non negativo (predefinito 1)</translation>
    </message>
    <message>
        <source>run the trials at 25 Hz wall clock through the real-time runner</source>
        <translation>esegue le prove a 25 Hz in tempo reale tramite l&apos;esecutore in tempo reale</translation>
    </message>
    <message>
        <source>start from an earlier set-up (a calibration.json)</source>
        <translation>parte da una configurazione precedente (un calibration.json)</translation>
    </message>
    <message>
        <source>record every trial into this database while it runs</source>
        <translation>registra ogni prova in questo database mentre si svolge</translation>
    </message>
    <message>
        <source>with --db: store the run as one session of this patient</source>
        <translation>con --db: salva l&apos;esecuzione come una seduta di questo paziente</translation>
    </message>
    <message>
        <source>with --patient: the session&apos;s date (default today)</source>
        <translation>con --patient: la data della seduta (predefinita oggi)</translation>
    </message>
    <message>
        <source>the virtual patient behind a RehaStim 1 and the exoskeleton board on pseudo-terminals</source>
        <translation>il paziente virtuale dietro un RehaStim 1 e la scheda dell&apos;esoscheletro su pseudo-terminali</translation>
    </message>
    <message>
        <source>bench check of one channel on a real stimulator (ramp, hold, Stop)</source>
        <translation>verifica di un canale su uno stimolatore reale (rampa, mantenimento, stop)</translation>
    </message>
    <message>
        <source>folder for the files rehastim1 and exoboard, each holding its device&apos;s path</source>
        <translation>cartella per i file rehastim1 ed exoboard, ciascuno con il percorso del suo dispositivo</translation>
    </message>
    <message>
        <source>the stimulator: rehastim1:PORT, rehastim2:PORT or rehamove3:PORT</source>
        <translation>lo stimolatore: rehastim1:PORT, rehastim2:PORT o rehamove3:PORT</translation>
    </message>
    <message>
        <source>1 biceps, 2 anterior deltoid, 3 posterior deltoid, 4 medial deltoid</source>
        <translation>1 bicipite, 2 deltoide anteriore, 3 deltoide posteriore, 4 deltoide mediale</translation>
    </message>
    <message>
        <source>charge to ramp up to and hold (uC, at most 40)</source>
        <translation>carica da raggiungere in rampa e mantenere (uC, al massimo 40)</translation>
    </message>
    <message>
        <source>length of the run, ramp included (s)</source>
        <translation>durata della prova, rampa inclusa (s)</translation>
    </message>
    <message>
        <source>acknowledgement wait per command (default: the device&apos;s)</source>
        <translation>attesa della conferma per comando (predefinita: quella del dispositivo)</translation>
    </message>
    <message>
        <source>run on this stimulator (rehastim1:PORT, rehastim2:PORT or rehamove3:PORT); needs --exoskeleton and --calibration</source>
        <translation>eseguire su questo stimolatore (rehastim1:PORT, rehastim2:PORT o rehamove3:PORT); richiede --exoskeleton e --calibration</translation>
    </message>
    <message>
        <source>run on this exoskeleton (exoboard:PORT[@BAUD])</source>
        <translation>eseguire su questo esoscheletro (exoboard:PORT[@BAUD])</translation>
    </message>
    <message>
        <source>with hardware: where an object of the task stands (global frame, m); repeatable</source>
        <translation>con hardware: dove si trova un oggetto del compito (sistema globale, m); ripetibile</translation>
    </message>
    <message>
        <source>instead of S1-S5, subjects sampled inside the cohort ranges from --seed</source>
        <translation>invece di S1-S5, soggetti estratti da --seed entro gli intervalli della coorte</translation>
    </message>
    <message>
        <source>with --cohort: subjects, 1 to 999 (default 20)</source>
        <translation>con --cohort: soggetti, da 1 a 999 (predefinito 20)</translation>
    </message>
    <message>
        <source>folder for S1 ... S5 (R01 ... with --cohort), tables.md and tables.csv</source>
        <translation>cartella per S1 ... S5 (R01 ... con --cohort), tables.md e tables.csv</translation>
    </message>
    <message>
        <source>the virtual patient (default S1); random:SEED is R01 of study --cohort random --seed SEED</source>
        <translation>il paziente virtuale (predefinito S1); random:SEED è R01 di study --cohort random --seed SEED</translation>
    </message>
    <message>
        <source>a fault drill on the virtual patient at T s of the task clock; repeatable (KIND: estop, encoder_freeze, encoder_nan, encoder_jump, stim_no_ack, stim_unplugged, brake_open:JOINT, extra_load:JOINT:NM, tracker_lost; docs/SAFETY.md)</source>
        <translation>un&apos;esercitazione di guasto sul paziente virtuale a T s dell&apos;orologio del compito; ripetibile (TIPO: estop, encoder_freeze, encoder_nan, encoder_jump, stim_no_ack, stim_unplugged, brake_open:JOINT, extra_load:JOINT:NM, tracker_lost; docs/SAFETY.md)</translation>
    </message>
    <message>
        <source>randomised trials with faults, each checked for the safety property</source>
        <translation>prove randomizzate con guasti, ciascuna verificata per la proprietà di sicurezza</translation>
    </message>
    <message>
        <source>trials, 1 to 100000</source>
        <translation>prove, da 1 a 100000</translation>
    </message>
    <message>
        <source>seed of the subjects and faults, a non-negative whole number</source>
        <translation>seme dei soggetti e dei guasti, un numero intero non negativo</translation>
    </message>
    <message>
        <source>also write each trial&apos;s files into DIR/T0001 ...</source>
        <translation>scrivi anche i file di ogni prova in DIR/T0001 ...</translation>
    </message>
    <message>
        <source>folder for soak.csv and summary.json</source>
        <translation>cartella per soak.csv e summary.json</translation>
    </message>
    <message>
        <source>listen for the MUNDUS central controller&apos;s datagrams during the task (runs on the wall clock; docs/MODULE_LINK.md)</source>
        <translation>ascolta i datagrammi del controllore centrale MUNDUS durante il compito (in tempo reale; docs/MODULE_LINK.md)</translation>
    </message>
    <message>
        <source>with --link: the HMAC-SHA256 key (the file&apos;s bytes without a trailing newline)</source>
        <translation>con --link: la chiave HMAC-SHA256 (i byte del file senza il ritorno a capo finale)</translation>
    </message>
    <message>
        <source>colour-marker positions (camera frame, m) of a recorded RGB-D sequence</source>
        <translation>posizioni dei marcatori colorati (sistema della telecamera, m) di una sequenza RGB-D registrata</translation>
    </message>
    <message>
        <source>the recorded folder: intrinsics.json, markers.json, frames.csv and its PNGs</source>
        <translation>la cartella registrata: intrinsics.json, markers.json, frames.csv e i suoi PNG</translation>
    </message>
    <message>
        <source>the marker positions, one row per frame and marker</source>
        <translation>le posizioni dei marcatori, una riga per fotogramma e marcatore</translation>
    </message>
    <message>
        <source>the camera that sees the hand and the objects during the trials (kinect1[:DIR] or replay:DIR; docs/CAMERA_TRACKER.md)</source>
        <translation>la telecamera che vede la mano e gli oggetti durante le prove (kinect1[:DIR] o replay:DIR; docs/CAMERA_TRACKER.md)</translation>
    </message>
    <message>
        <source>no trial-to-trial learning of the start charges (as trial)</source>
        <translation>nessun apprendimento delle cariche iniziali da una prova all&apos;altra (come trial)</translation>
    </message>
    <message>
        <source>each repetition starts the rotation and elbow from the paper&apos;s rule, not from what the earlier repetitions of the same movement needed</source>
        <translation>ogni ripetizione avvia rotazione e gomito con la regola dell&apos;articolo, non con ciò che servì alle ripetizioni precedenti dello stesso movimento</translation>
    </message>
    <message>
        <source>rest between trials in seconds, 0 to 600 (default 60; shorter rests tire the muscles)</source>
        <translation>pausa tra le prove in secondi, da 0 a 600 (predefinito 60; pause più brevi affaticano i muscoli)</translation>
    </message>
    <message>
        <source>the virtual patient tires X times faster and recovers X times slower, 1 to 20 (default 1)</source>
        <translation>il paziente virtuale si affatica X volte più in fretta e recupera X volte più lentamente, da 1 a 20 (predefinito 1)</translation>
    </message>
    <message>
        <source>auto: when the fatigue watch warns, identify the shoulder&apos;s step response again before the next trial (default off)</source>
        <translation>auto: quando il controllo della fatica avvisa, identificare di nuovo la risposta al gradino della spalla prima della prova successiva (predefinito off)</translation>
    </message>
    <message>
        <source>reachstim (default): ours; paper: the paper&apos;s controllers with its printed constants, no slip correction, lock anticipation or settle watch</source>
        <translation>reachstim (predefinito): i nostri; paper: i controllori dell&apos;articolo con le costanti stampate, senza correzione dello slittamento, anticipo del blocco o controllo di assestamento</translation>
    </message>
    <message>
        <source>our controller without the tracker&apos;s final correction of each movement (the paper&apos;s never has it)</source>
        <translation>il nostro controllore senza la correzione finale di ogni movimento da parte del tracker (quello dell&apos;articolo non la ha mai)</translation>
    </message>
    <message>
        <source>how the set-up&apos;s 12 calibration poses carry the arm&apos;s weight: resting in the shells (ours, the default), or held by the therapist&apos;s hands (the paper&apos;s; the default with --controller paper)</source>
        <translation>come le 12 pose di calibrazione della configurazione portano il peso del braccio: appoggiato nei gusci (le nostre, predefinito) o sostenuto dalle mani del terapista (quelle dell&apos;articolo; predefinito con --controller paper)</translation>
    </message>
</context>
<context>
    <name>EventMarkers</name>
    <message>
        <source>info</source>
        <translation>info</translation>
    </message>
    <message>
        <source>phase</source>
        <translation>fase</translation>
    </message>
    <message>
        <source>answer</source>
        <translation>risposta</translation>
    </message>
    <message>
        <source>slip</source>
        <translation>slittam.</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>guasto</translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation>ARRESTO</translation>
    </message>
    <message>
        <source>overrun</source>
        <translation>ritardo ciclo</translation>
    </message>
    <message>
        <source>fatigue</source>
        <translation>fatica</translation>
    </message>
</context>
<context>
    <name>TaskTexts</name>
    <message>
        <source>Grasp the cup handle.</source>
        <translation>Afferri il manico della tazza.</translation>
    </message>
    <message>
        <source>Let go of the cup.</source>
        <translation>Lasci la tazza.</translation>
    </message>
    <message>
        <source>Finished drinking? GO puts the cup back.</source>
        <translation>Ha finito di bere? AVANTI rimette a posto la tazza.</translation>
    </message>
    <message>
        <source>Grasp the object.</source>
        <translation>Afferri l&apos;oggetto.</translation>
    </message>
    <message>
        <source>Let go of the object.</source>
        <translation>Lasci l&apos;oggetto.</translation>
    </message>
    <message>
        <source>Touch the spot now.</source>
        <translation>Tocchi ora il punto.</translation>
    </message>
    <message>
        <source>Open the hand.</source>
        <translation>Apra la mano.</translation>
    </message>
    <message>
        <source>Close the hand.</source>
        <translation>Chiuda la mano.</translation>
    </message>
    <message>
        <source>Drink from a cup</source>
        <translation>Bere da una tazza</translation>
    </message>
    <message>
        <source>Move an object on the table</source>
        <translation>Spostare un oggetto sul tavolo</translation>
    </message>
    <message>
        <source>Push the alarm button</source>
        <translation>Premere il pulsante di allarme</translation>
    </message>
    <message>
        <source>Touch a spot on the body</source>
        <translation>Toccare un punto del corpo</translation>
    </message>
    <message>
        <source>above the button</source>
        <translation>sopra il pulsante</translation>
    </message>
    <message>
        <source>above the object</source>
        <translation>sopra l&apos;oggetto</translation>
    </message>
    <message>
        <source>above the table</source>
        <translation>sopra il tavolo</translation>
    </message>
    <message>
        <source>above the target</source>
        <translation>sopra il bersaglio</translation>
    </message>
    <message>
        <source>approach</source>
        <translation>avvicinamento</translation>
    </message>
    <message>
        <source>back up</source>
        <translation>arretramento</translation>
    </message>
    <message>
        <source>leave</source>
        <translation>allontanamento</translation>
    </message>
    <message>
        <source>lift</source>
        <translation>sollevamento</translation>
    </message>
    <message>
        <source>mouth</source>
        <translation>bocca</translation>
    </message>
    <message>
        <source>object</source>
        <translation>oggetto</translation>
    </message>
    <message>
        <source>place</source>
        <translation>appoggio</translation>
    </message>
    <message>
        <source>press</source>
        <translation>pressione</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>riposo</translation>
    </message>
    <message>
        <source>retract</source>
        <translation>ritrazione</translation>
    </message>
    <message>
        <source>touch</source>
        <translation>contatto</translation>
    </message>
    <message>
        <source>no task</source>
        <translation>nessuna attività</translation>
    </message>
    <message>
        <source>ready: waiting for START</source>
        <translation>pronto: in attesa di AVVIA</translation>
    </message>
    <message>
        <source>confirming the start</source>
        <translation>conferma dell&apos;avvio</translation>
    </message>
    <message>
        <source>moving the arm</source>
        <translation>movimento del braccio</translation>
    </message>
    <message>
        <source>waiting for the hand</source>
        <translation>in attesa della mano</translation>
    </message>
    <message>
        <source>waiting for GO or STOP</source>
        <translation>in attesa di AVANTI o STOP</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>completata</translation>
    </message>
    <message>
        <source>stopped by the user</source>
        <translation>interrotta dall&apos;utente</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>annullata</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>ARRESTO DI EMERGENZA</translation>
    </message>
    <message>
        <source>nothing (the system is busy)</source>
        <translation>niente (il sistema è occupato)</translation>
    </message>
    <message>
        <source>select START</source>
        <translation>selezionare AVVIA</translation>
    </message>
    <message>
        <source>confirm or cancel the task</source>
        <translation>confermare o annullare l&apos;attività</translation>
    </message>
    <message>
        <source>answer GO or STOP</source>
        <translation>rispondere AVANTI o STOP</translation>
    </message>
    <message>
        <source>do the hand action, then report it done</source>
        <translation>eseguire l&apos;azione della mano, poi segnalarla come fatta</translation>
    </message>
    <message>
        <source>Return the arm to rest</source>
        <translation>Riportare il braccio a riposo</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>arresto di emergenza</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrotta</translation>
    </message>
    <message>
        <source>emergency button</source>
        <translation>pulsante di emergenza</translation>
    </message>
    <message>
        <source>gaze screen&apos;s emergency icon</source>
        <translation>icona di emergenza dello schermo a controllo oculare</translation>
    </message>
    <message>
        <source>keyboard</source>
        <translation>tastiera</translation>
    </message>
    <message>
        <source>network stop message</source>
        <translation>messaggio di arresto dalla rete</translation>
    </message>
    <message>
        <source>software</source>
        <translation>software</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>ReachStim on the virtual patient</source>
        <translation>ReachStim sul paziente virtuale</translation>
    </message>
    <message>
        <source>Run faster than real time (virtual clock).</source>
        <translation>Esegui più veloce del tempo reale (orologio virtuale).</translation>
    </message>
    <message>
        <source>Speed of the fast mode.</source>
        <translation>Velocità della modalità rapida.</translation>
    </message>
    <message>
        <source>Virtual patient S1..S5.</source>
        <translation>Paziente virtuale S1..S5.</translation>
    </message>
    <message>
        <source>Virtual patient seed.</source>
        <translation>Seme (seed) del paziente virtuale.</translation>
    </message>
    <message>
        <source>User-interface language: system (the system locale), en, de or it.</source>
        <translation>Lingua dell&apos;interfaccia: system (lingua del sistema), en, de o it.</translation>
    </message>
    <message>
        <source>Unknown language &apos;%1&apos;: use %2.</source>
        <translation>Lingua sconosciuta «%1»: usare %2.</translation>
    </message>
    <message>
        <source>Record into this SQLite file (default: the stored preference).</source>
        <translation>Registra in questo file SQLite (predefinito: l&apos;impostazione salvata).</translation>
    </message>
    <message>
        <source>The devices: sim (the virtual patient, the default).</source>
        <translation>I dispositivi: sim (il paziente virtuale, predefinito).</translation>
    </message>
    <message>
        <source>The devices could not be opened: %1</source>
        <translation>Impossibile aprire i dispositivi: %1</translation>
    </message>
    <message>
        <source>A real stimulator in place of the backend&apos;s own: rehastim1:PORT, rehastim2:PORT or rehamove3:PORT.</source>
        <translation>Uno stimolatore reale al posto di quello del backend: rehastim1:PORT, rehastim2:PORT o rehamove3:PORT.</translation>
    </message>
    <message>
        <source>A real exoskeleton in place of the backend&apos;s own: exoboard:PORT[@BAUD].</source>
        <translation>Un esoscheletro reale al posto di quello del backend: exoboard:PORT[@BAUD].</translation>
    </message>
    <message>
        <source>The gaze source: mouse (the default) or pupil:tcp://HOST:PORT[/SURFACE].</source>
        <translation>La sorgente dello sguardo: mouse (predefinita) o pupil:tcp://HOST:PORT[/SURFACE].</translation>
    </message>
    <message>
        <source>Listen for the MUNDUS central controller&apos;s datagrams: udp:HOST:PORT.</source>
        <translation>Ascolta i datagrammi del controllore centrale MUNDUS: udp:HOST:PORT.</translation>
    </message>
    <message>
        <source>The link&apos;s HMAC-SHA256 key file (needed off loopback).</source>
        <translation>Il file della chiave HMAC-SHA256 del collegamento (necessario fuori dal loopback).</translation>
    </message>
    <message>
        <source>A camera in place of the backend&apos;s hand tracker: kinect1[:DIR] or replay:DIR.</source>
        <translation>Una telecamera al posto del tracker della mano del backend: kinect1[:DIR] o replay:DIR.</translation>
    </message>
</context>
<context>
    <name>reachstim::ArmView</name>
    <message>
        <source>Top view (forward up)</source>
        <translation>Vista dall&apos;alto (avanti in alto)</translation>
    </message>
    <message>
        <source>Side view (forward right)</source>
        <translation>Vista laterale (avanti a destra)</translation>
    </message>
    <message>
        <source>no pose</source>
        <translation>nessuna posa</translation>
    </message>
</context>
<context>
    <name>reachstim::EmergencyStopButton</name>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>ARRESTO DI EMERGENZA</translation>
    </message>
    <message>
        <source>Stops all stimulation and locks every brake at once (Space or Esc)</source>
        <translation>Interrompe subito ogni stimolazione e blocca tutti i freni (Spazio o Esc)</translation>
    </message>
</context>
<context>
    <name>reachstim::GazeScreen</name>
    <message>
        <source>Cup</source>
        <translation>Tazza</translation>
    </message>
    <message>
        <source>Object to move</source>
        <translation>Oggetto da spostare</translation>
    </message>
    <message>
        <source>Alarm button</source>
        <translation>Pulsante di allarme</translation>
    </message>
    <message>
        <source>Touch body spot</source>
        <translation>Toccare un punto del corpo</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Riposo</translation>
    </message>
    <message>
        <source>EMERGENCY
STOP</source>
        <translation>ARRESTO DI
EMERGENZA</translation>
    </message>
    <message>
        <source>START</source>
        <translation>AVVIA</translation>
    </message>
    <message>
        <source>CONFIRM</source>
        <translation>CONFERMA</translation>
    </message>
    <message>
        <source>BACK</source>
        <translation>INDIETRO</translation>
    </message>
    <message>
        <source>CANCEL</source>
        <translation>ANNULLA</translation>
    </message>
    <message>
        <source>GO</source>
        <translation>AVANTI</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOP</translation>
    </message>
    <message>
        <source>Look at START to begin.</source>
        <translation>Guardi AVVIA per iniziare.</translation>
    </message>
    <message>
        <source>Start? Look at CONFIRM or CANCEL.</source>
        <translation>Avviare? Guardi CONFERMA o ANNULLA.</translation>
    </message>
    <message>
        <source>Look at what you want to reach.</source>
        <translation>Guardi ciò che vuole raggiungere.</translation>
    </message>
    <message>
        <source>%1? Look at CONFIRM or CANCEL.</source>
        <translation>%1? Guardi CONFERMA o ANNULLA.</translation>
    </message>
    <message>
        <source>Moving. Look at EMERGENCY STOP to stop everything.</source>
        <translation>Movimento in corso. Guardi ARRESTO DI EMERGENZA per fermare tutto.</translation>
    </message>
    <message>
        <source>Continue?</source>
        <translation>Continuare?</translation>
    </message>
    <message>
        <source>Emergency stop: stimulation off, brakes locked.
The therapist restarts the system.</source>
        <translation>Arresto di emergenza: stimolazione disattivata, freni bloccati.
Il terapista riavvia il sistema.</translation>
    </message>
    <message>
        <source>no camera image: placeholder table</source>
        <translation>nessuna immagine della telecamera: tavolo segnaposto</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::BedsideController</name>
    <message>
        <source>The 25 Hz loop did not start: %1</source>
        <translation>Il ciclo a 25 Hz non è partito: %1</translation>
    </message>
    <message>
        <source>No stimulator, exoskeleton and tracker to work with (%1).</source>
        <translation>Nessuno stimolatore, esoscheletro e tracker con cui lavorare (%1).</translation>
    </message>
    <message>
        <source>The fast mode runs a simulated world faster than real time; %1 has none.</source>
        <translation>La modalità veloce fa scorrere un mondo simulato più veloce del tempo reale; %1 non ne ha.</translation>
    </message>
    <message>
        <source>Fault drills are for the virtual patient; %1 cannot break on request.</source>
        <translation>Le esercitazioni di guasto sono per il paziente virtuale; %1 non può guastarsi a richiesta.</translation>
    </message>
    <message>
        <source>Too many faults waiting to be armed; try again.</source>
        <translation>Troppi guasti in attesa di essere attivati; riprovare.</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::DeviceStatusPanel</name>
    <message>
        <source>idle</source>
        <translation>inattivo</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>connesso</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>guasto</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>non connesso</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;SAFE STATE: stimulation off, brakes locked%1&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c62828&apos;&gt;STATO SICURO: stimolazione disattivata, freni bloccati%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Virtual patient</source>
        <translation>Paziente virtuale</translation>
    </message>
    <message>
        <source>Stimulator</source>
        <translation>Stimolatore</translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation>Esoscheletro</translation>
    </message>
    <message>
        <source>Tracker</source>
        <translation>Tracker</translation>
    </message>
    <message>
        <source>Gaze</source>
        <translation>Sguardo</translation>
    </message>
    <message>
        <source>LOST</source>
        <translation>PERSO</translation>
    </message>
    <message>
        <source>no valid encoder angles</source>
        <translation>nessun angolo valido dagli encoder</translation>
    </message>
    <message>
        <source>not acknowledging</source>
        <translation>non conferma</translation>
    </message>
    <message>
        <source>hand not seen</source>
        <translation>mano non vista</translation>
    </message>
    <message>
        <source>%1 lost: %2</source>
        <translation>%1 perso: %2</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::FaultDrillDialog</name>
    <message>
        <source>Emergency stop pressed</source>
        <translation>Arresto di emergenza premuto</translation>
    </message>
    <message>
        <source>Encoders freeze</source>
        <translation>Gli encoder si bloccano</translation>
    </message>
    <message>
        <source>An encoder reports no number</source>
        <translation>Un encoder non riporta un numero</translation>
    </message>
    <message>
        <source>An encoder jumps by 20°</source>
        <translation>Un encoder salta di 20°</translation>
    </message>
    <message>
        <source>Stimulator stops acknowledging</source>
        <translation>Lo stimolatore smette di confermare</translation>
    </message>
    <message>
        <source>Stimulator unplugged</source>
        <translation>Stimolatore scollegato</translation>
    </message>
    <message>
        <source>A brake fails open</source>
        <translation>Un freno cede (aperto)</translation>
    </message>
    <message>
        <source>Extra load on a joint</source>
        <translation>Carico aggiuntivo su un&apos;articolazione</translation>
    </message>
    <message>
        <source>Tracker loses the hand</source>
        <translation>Il tracker perde la mano</translation>
    </message>
    <message>
        <source>shoulder elevation</source>
        <translation>elevazione della spalla</translation>
    </message>
    <message>
        <source>shoulder rotation</source>
        <translation>rotazione della spalla</translation>
    </message>
    <message>
        <source>elbow</source>
        <translation>gomito</translation>
    </message>
    <message>
        <source>Fault drill (virtual patient)</source>
        <translation>Esercitazione di guasto (paziente virtuale)</translation>
    </message>
    <message>
        <source>Break the virtual patient on purpose and watch ReachStim stop safely: the header names the cause. Repair the devices, then reset the safe state.</source>
        <translation>Guastare di proposito il paziente virtuale e osservare ReachStim fermarsi in sicurezza: l&apos;intestazione indica la causa. Poi riparare i dispositivi e azzerare lo stato sicuro.</translation>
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
        <translation>subito</translation>
    </message>
    <message>
        <source>Fault:</source>
        <translation>Guasto:</translation>
    </message>
    <message>
        <source>Joint:</source>
        <translation>Articolazione:</translation>
    </message>
    <message>
        <source>Extra torque:</source>
        <translation>Coppia aggiuntiva:</translation>
    </message>
    <message>
        <source>After:</source>
        <translation>Dopo:</translation>
    </message>
    <message>
        <source>Arm fault</source>
        <translation>Attiva il guasto</translation>
    </message>
    <message>
        <source>Repair all devices</source>
        <translation>Ripara tutti i dispositivi</translation>
    </message>
    <message>
        <source>Devices repaired; faults not injected yet dropped. Reset the safe state to go on.</source>
        <translation>Dispositivi riparati; i guasti non ancora iniettati sono stati scartati. Azzerare lo stato sicuro per continuare.</translation>
    </message>
    <message>
        <source>Injected %1 faults, the last: %2.</source>
        <translation>%1 guasti iniettati, l&apos;ultimo: %2.</translation>
    </message>
    <message>
        <source>Injected: %1.</source>
        <translation>Iniettato: %1.</translation>
    </message>
    <message>
        <source>Not armed: %1</source>
        <translation>Non attivato: %1</translation>
    </message>
    <message>
        <source>Armed: %1, in %2 s.</source>
        <translation>Attivato: %1, tra %2 s.</translation>
    </message>
    <message>
        <source>Armed: %1, now.</source>
        <translation>Attivato: %1, subito.</translation>
    </message>
    <message>
        <source>Fault drill: %1</source>
        <translation>Esercitazione di guasto: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::GazeLink</name>
    <message>
        <source>Please wait: the arm is moving.</source>
        <translation>Attenda: il braccio si sta muovendo.</translation>
    </message>
    <message>
        <source>Gaze choice &apos;%1&apos; starts no task.</source>
        <translation>La scelta con lo sguardo «%1» non avvia alcuna attività.</translation>
    </message>
    <message>
        <source>Eye tracker: tracking (%1).</source>
        <translation>Eye tracker: in tracciamento (%1).</translation>
    </message>
    <message>
        <source>Eye tracker lost: the selection was cancelled. The mouse is the gaze until it is back.</source>
        <translation>Eye tracker perso: la selezione è stata annullata. Finché non torna, il mouse fa da sguardo.</translation>
    </message>
    <message>
        <source>Eye tracker lost. The mouse is the gaze until it is back.</source>
        <translation>Eye tracker perso. Finché non torna, il mouse fa da sguardo.</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::GuiRecording</name>
    <message numerus="yes">
        <source>%n trial(s) of an earlier run was interrupted and kept (marked interrupted).</source>
        <translation>
            <numerusform>%n prova di un&apos;esecuzione precedente è stata interrotta e conservata (contrassegnata come interrotta).</numerusform>
            <numerusform>%n prove di un&apos;esecuzione precedente sono state interrotte e conservate (contrassegnate come interrotte).</numerusform>
        </translation>
    </message>
    <message>
        <source>Session %1 of patient %2 started.</source>
        <translation>Sessione %1 del paziente %2 avviata.</translation>
    </message>
    <message>
        <source>Recording failed: the trial stops at the end of this movement and holds the arm.</source>
        <translation>Registrazione non riuscita: la prova si ferma alla fine di questo movimento e tiene il braccio.</translation>
    </message>
    <message>
        <source>Recording failed: the trial was stopped now.</source>
        <translation>Registrazione non riuscita: la prova è stata fermata subito.</translation>
    </message>
    <message>
        <source>Trial %1 stored (%2, %3 samples, %4 records lost).</source>
        <translation>Prova %1 salvata (%2, %3 campioni, %4 record persi).</translation>
    </message>
    <message>
        <source>Trial %1 could not be closed: %2. What was written is kept.</source>
        <translation>Impossibile chiudere la prova %1: %2. Quanto già scritto viene conservato.</translation>
    </message>
    <message>
        <source>Calibration %1 stored with the session.</source>
        <translation>Calibrazione %1 salvata con la sessione.</translation>
    </message>
    <message>
        <source>The calibration was not stored in the database: %1</source>
        <translation>La calibrazione non è stata salvata nel database: %1</translation>
    </message>
    <message>
        <source>Recording failed: %1. What was recorded so far is kept. Stop the trial at the end of this movement or now?</source>
        <translation>Registrazione non riuscita: %1. Quanto registrato finora viene conservato. Fermare la prova alla fine di questo movimento o subito?</translation>
    </message>
    <message>
        <source>Recording trial %1: %2 samples written, %3 lost.</source>
        <translation>Registrazione prova %1: %2 campioni scritti, %3 persi.</translation>
    </message>
    <message>
        <source>Writes are failing and are retried.</source>
        <translation>Le scritture non riescono e vengono ripetute.</translation>
    </message>
    <message>
        <source>Recording into %1</source>
        <translation>Registrazione in %1</translation>
    </message>
    <message>
        <source>Not recording: %1. The file was left untouched.</source>
        <translation>Nessuna registrazione: %1. Il file non è stato modificato.</translation>
    </message>
    <message>
        <source>Not recording: no database file was chosen.</source>
        <translation>Nessuna registrazione: non è stato scelto alcun file di database.</translation>
    </message>
    <message>
        <source>Patient %1, session %2 of %3%4</source>
        <translation>Paziente %1, sessione %2 del %3%4</translation>
    </message>
    <message>
        <source>, therapist %1</source>
        <translation>, terapista %1</translation>
    </message>
    <message>
        <source>No patient chosen: trials are recorded without a session.</source>
        <translation>Nessun paziente scelto: le prove vengono registrate senza sessione.</translation>
    </message>
    <message numerus="yes">
        <source>The virtual patient is as on %1 after %n earlier session(s): electrodes placed again, the day&apos;s fatigue, the training so far.</source>
        <translation>
            <numerusform>Il paziente virtuale è come il %1 dopo %n sessione precedente: elettrodi riposizionati, la fatica del giorno, l&apos;allenamento finora.</numerusform>
            <numerusform>Il paziente virtuale è come il %1 dopo %n sessioni precedenti: elettrodi riposizionati, la fatica del giorno, l&apos;allenamento finora.</numerusform>
        </translation>
    </message>
    <message>
        <source>The database server is unreachable: the samples wait in memory and are written when it is back.</source>
        <translation>Il server del database non è raggiungibile: i campioni attendono in memoria e vengono scritti quando torna disponibile.</translation>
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
        <translation>1  Configurazione</translation>
    </message>
    <message>
        <source>2  Task trial</source>
        <translation>2  Prova dell&apos;attività</translation>
    </message>
    <message>
        <source>3  Results</source>
        <translation>3  Risultati</translation>
    </message>
    <message>
        <source>Safe state reset by the therapist.</source>
        <translation>Stato sicuro ripristinato dal terapista.</translation>
    </message>
    <message>
        <source>Trial %1 %2: %3 movements.</source>
        <translation>Prova %1 %2: %3 movimenti.</translation>
    </message>
    <message>
        <source>real time, 25 Hz</source>
        <translation>tempo reale, 25 Hz</translation>
    </message>
    <message>
        <source>fast mode, %1× real time</source>
        <translation>modalità rapida, %1× tempo reale</translation>
    </message>
    <message>
        <source>&lt;b&gt;Patient:&lt;/b&gt; %1 (virtual patient, seed %2) &amp;nbsp; &lt;b&gt;Session:&lt;/b&gt; %3 &amp;nbsp; &lt;b&gt;Loop:&lt;/b&gt; %4</source>
        <translation>&lt;b&gt;Paziente:&lt;/b&gt; %1 (paziente virtuale, seed %2) &amp;nbsp; &lt;b&gt;Sessione:&lt;/b&gt; %3 &amp;nbsp; &lt;b&gt;Ciclo:&lt;/b&gt; %4</translation>
    </message>
    <message>
        <source>Reset safe state (therapist)</source>
        <translation>Ripristina stato sicuro (terapista)</translation>
    </message>
    <message>
        <source>ReachStim — gaze screen</source>
        <translation>ReachStim – schermo a controllo oculare</translation>
    </message>
    <message>
        <source>Emergency stop (%1): stimulation off, brakes locked. Reset needs the therapist.</source>
        <translation>Arresto di emergenza (%1): stimolazione disattivata, freni bloccati. Il ripristino spetta al terapista.</translation>
    </message>
    <message>
        <source>No calibration loaded: %1</source>
        <translation>Nessuna calibrazione caricata: %1</translation>
    </message>
    <message>
        <source>Set-up from the patient&apos;s last good calibration (database).</source>
        <translation>Configurazione dall&apos;ultima calibrazione valida del paziente (database).</translation>
    </message>
    <message>
        <source>4  Progress</source>
        <translation>4  Andamento</translation>
    </message>
    <message>
        <source>%1 lost (%2): stimulation off, brakes locked. Reconnect it and restart ReachStim.</source>
        <translation>%1 perso (%2): stimolazione spenta, freni bloccati. Ricollegarlo e riavviare ReachStim.</translation>
    </message>
    <message>
        <source>&amp;Training</source>
        <translation>&amp;Addestramento</translation>
    </message>
    <message>
        <source>&amp;Fault drill…</source>
        <translation>&amp;Esercitazione di guasto…</translation>
    </message>
    <message>
        <source>Break the virtual patient on purpose, to rehearse the safe stop.</source>
        <translation>Guastare di proposito il paziente virtuale, per esercitarsi nell&apos;arresto sicuro.</translation>
    </message>
    <message>
        <source>Fault drills need the virtual patient; real devices cannot break on request.</source>
        <translation>Le esercitazioni di guasto richiedono il paziente virtuale; i dispositivi reali non possono guastarsi a richiesta.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Fatigue:&lt;/b&gt; %1. Let the patient rest, or identify the shoulder again between trials (Set-up: shoulder step response).</source>
        <translation>&lt;b&gt;Fatica:&lt;/b&gt; %1. Far riposare il paziente, o identificare di nuovo la spalla tra le prove (Configurazione: risposta al gradino della spalla).</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::ProgressPanel</name>
    <message>
        <source>Reload</source>
        <translation>Ricarica</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>Esporta CSV</translation>
    </message>
    <message>
        <source>PDF report</source>
        <translation>Rapporto PDF</translation>
    </message>
    <message>
        <source>Cannot load the progress: %1</source>
        <translation>Impossibile caricare l&apos;andamento: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s)</source>
        <translation>
            <numerusform>%n sessione</numerusform>
            <numerusform>%n sessioni</numerusform>
        </translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Salvato: %1</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Esportazione non riuscita: %1</translation>
    </message>
    <message numerus="yes">
        <source>Saved %1 (%n page(s))</source>
        <translation>
            <numerusform>Salvato: %1 (%n pagina)</numerusform>
            <numerusform>Salvato: %1 (%n pagine)</numerusform>
        </translation>
    </message>
    <message>
        <source>PDF report failed: %1</source>
        <translation>Rapporto PDF non riuscito: %1</translation>
    </message>
    <message>
        <source>Export progress</source>
        <translation>Esporta andamento</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>File CSV (*.csv)</translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation>Rapporto sull&apos;andamento</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>File PDF (*.pdf)</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::ProgressTab</name>
    <message>
        <source>Session report (PDF)…</source>
        <translation>Rapporto della seduta (PDF)…</translation>
    </message>
    <message>
        <source>Patient, calibration summary, every trial&apos;s movements and plots of angles and charges.</source>
        <translation>Paziente, riepilogo della calibrazione, i movimenti di ogni prova e i grafici di angoli e cariche.</translation>
    </message>
    <message>
        <source>Not recording: there is no progress to show.</source>
        <translation>Nessuna registrazione: non c&apos;è alcun andamento da mostrare.</translation>
    </message>
    <message>
        <source>Choose the patient and start a session (header) to see the progress.</source>
        <translation>Scegliere il paziente e avviare una seduta (intestazione) per vedere l&apos;andamento.</translation>
    </message>
    <message>
        <source>Patient %1: progress over the recorded sessions.</source>
        <translation>Paziente %1: andamento nelle sedute registrate.</translation>
    </message>
    <message>
        <source>Session report</source>
        <translation>Rapporto della seduta</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>File PDF (*.pdf)</translation>
    </message>
    <message numerus="yes">
        <source>Session report written: %1 (%n page(s)).</source>
        <translation>
            <numerusform>Rapporto della seduta scritto: %1 (%n pagina).</numerusform>
            <numerusform>Rapporto della seduta scritto: %1 (%n pagine).</numerusform>
        </translation>
    </message>
    <message>
        <source>Session report not written: %1</source>
        <translation>Rapporto della seduta non scritto: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::RecordingPanel</name>
    <message>
        <source>Patient and session…</source>
        <translation>Paziente e sessione…</translation>
    </message>
    <message>
        <source>Stop at the end of this movement</source>
        <translation>Ferma alla fine di questo movimento</translation>
    </message>
    <message>
        <source>Stop now</source>
        <translation>Ferma subito</translation>
    </message>
    <message>
        <source>The session was not started: %1</source>
        <translation>La sessione non è stata avviata: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::ResultsPanel</name>
    <message>
        <source>Folder…</source>
        <translation>Cartella…</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>Esporta CSV</translation>
    </message>
    <message>
        <source>Export folder</source>
        <translation>Cartella di esportazione</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Esportato: %1</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Esportazione non riuscita: %1</translation>
    </message>
    <message>
        <source>Export folder: %1</source>
        <translation>Cartella di esportazione: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SessionDialog</name>
    <message>
        <source>Patient and session</source>
        <translation>Paziente e sessione</translation>
    </message>
    <message>
        <source>pseudonymised code, e.g. P-0042 (no name)</source>
        <translation>codice pseudonimizzato, ad es. P-0042 (nessun nome)</translation>
    </message>
    <message>
        <source>optional; stored when the patient is new</source>
        <translation>facoltativo; salvato se il paziente è nuovo</translation>
    </message>
    <message>
        <source>fit, spring setting, strap positions</source>
        <translation>vestibilità, regolazione delle molle, posizione delle cinghie</translation>
    </message>
    <message>
        <source>electrode sizes and placement</source>
        <translation>dimensioni e posizionamento degli elettrodi</translation>
    </message>
    <message>
        <source>Patient code</source>
        <translation>Codice paziente</translation>
    </message>
    <message>
        <source>Patient notes</source>
        <translation>Note sul paziente</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation>Terapista</translation>
    </message>
    <message>
        <source>Exoskeleton set-up</source>
        <translation>Configurazione dell&apos;esoscheletro</translation>
    </message>
    <message>
        <source>Electrode set-up</source>
        <translation>Configurazione degli elettrodi</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>Avvia sessione</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SessionRecords</name>
    <message>
        <source>no database file was chosen</source>
        <translation>non è stato scelto alcun file di database</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SetupController</name>
    <message>
        <source>virtual patient %1 (%2)</source>
        <translation>paziente virtuale %1 (%2)</translation>
    </message>
    <message>
        <source>real time, 25 Hz</source>
        <translation>tempo reale, 25 Hz</translation>
    </message>
    <message>
        <source>fast mode</source>
        <translation>modalità rapida</translation>
    </message>
    <message>
        <source>The emergency stop is raised: reset it in the main window first.</source>
        <translation>L&apos;arresto di emergenza è attivo: lo ripristini prima nella finestra principale.</translation>
    </message>
    <message>
        <source>%1 %2–%3 µC</source>
        <translation>%1 %2–%3 µC</translation>
    </message>
    <message>
        <source>Thresholds: %1</source>
        <translation>Soglie: %1</translation>
    </message>
    <message>
        <source>Kinematics: RMS %1 cm over %2 poses; upper arm %3 cm, forearm %4 cm</source>
        <translation>Cinematica: RMS %1 cm su %2 pose; braccio %3 cm, avambraccio %4 cm</translation>
    </message>
    <message>
        <source>Shoulder: fit %1 %, delay %2 samples, controller designed</source>
        <translation>Spalla: adattamento %1 %, ritardo %2 campioni, controllore progettato</translation>
    </message>
    <message>
        <source>Rest and mouth taught</source>
        <translation>Posizioni di riposo e bocca memorizzate</translation>
    </message>
    <message>
        <source>Bedside time %1 s (simulated), wall-clock %2 s</source>
        <translation>Tempo al letto del paziente %1 s (simulato), tempo reale %2 s</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SetupTab</name>
    <message>
        <source>Load an earlier set-up (calibration.json)…</source>
        <translation>Carica una configurazione precedente (calibration.json)…</translation>
    </message>
    <message>
        <source>Run the set-up again</source>
        <translation>Ripeti la configurazione</translation>
    </message>
    <message>
        <source>Stored as %1</source>
        <translation>Salvato come %1</translation>
    </message>
    <message>
        <source>The set-up was cancelled; the arm is held by the brakes.</source>
        <translation>La configurazione è stata annullata; il braccio è tenuto dai freni.</translation>
    </message>
    <message>
        <source>Load calibration.json</source>
        <translation>Carica calibration.json</translation>
    </message>
    <message>
        <source>Calibration (calibration.json *.json)</source>
        <translation>Calibrazione (calibration.json *.json)</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>Caricato: %1</translation>
    </message>
    <message>
        <source>Could not load %1: %2</source>
        <translation>Impossibile caricare %1: %2</translation>
    </message>
    <message>
        <source>Set-up loaded from %1.</source>
        <translation>Configurazione caricata da %1.</translation>
    </message>
    <message>
        <source>Use last good calibration</source>
        <translation>Usa l&apos;ultima calibrazione valida</translation>
    </message>
    <message>
        <source>Skip the wizard: the patient&apos;s newest calibration accepted in an earlier session</source>
        <translation>Salta la procedura guidata: la calibrazione più recente del paziente accettata in una sessione precedente</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::SetupWizard</name>
    <message>
        <source>Set-up</source>
        <translation>Configurazione</translation>
    </message>
    <message>
        <source>calibration.json was not written: %1</source>
        <translation>calibration.json non è stato scritto: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::TrialController</name>
    <message>
        <source>No trial yet.</source>
        <translation>Nessuna prova finora.</translation>
    </message>
    <message>
        <source> — movement %1: %2</source>
        <translation> – movimento %1: %2</translation>
    </message>
    <message>
        <source> (paused: holds at the next question)</source>
        <translation> (in pausa: si ferma alla domanda successiva)</translation>
    </message>
</context>
<context>
    <name>reachstim::gui::TrialPanel</name>
    <message>
        <source>Task</source>
        <translation>Attività</translation>
    </message>
    <message>
        <source>The virtual patient&apos;s user answers by itself</source>
        <translation>L&apos;utente del paziente virtuale risponde da solo</translation>
    </message>
    <message>
        <source>Task:</source>
        <translation>Attività:</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Esegui</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Finishes the movement in progress, then holds at the next question with stimulation off and all brakes locked. Abort stops at once.</source>
        <translation>Completa il movimento in corso, poi si ferma alla domanda successiva con la stimolazione disattivata e tutti i freni bloccati. Interrompi ferma subito.</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Interrompi</translation>
    </message>
    <message>
        <source>Stops the task at once: stimulation off, all brakes locked.</source>
        <translation>Ferma subito l&apos;attività: stimolazione disattivata, tutti i freni bloccati.</translation>
    </message>
    <message>
        <source>Pause holds at the next question (the running movement ends first); Abort stops at once.</source>
        <translation>Pausa si ferma alla domanda successiva (prima termina il movimento in corso); Interrompi ferma subito.</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Ora</translation>
    </message>
    <message>
        <source>Step:</source>
        <translation>Passo:</translation>
    </message>
    <message>
        <source>The user is asked to:</source>
        <translation>All&apos;utente si chiede di:</translation>
    </message>
    <message>
        <source>Answer for the user</source>
        <translation>Rispondi per l&apos;utente</translation>
    </message>
    <message>
        <source>START</source>
        <translation>AVVIA</translation>
    </message>
    <message>
        <source>GO / confirm</source>
        <translation>AVANTI / conferma</translation>
    </message>
    <message>
        <source>STOP / cancel</source>
        <translation>STOP / annulla</translation>
    </message>
    <message>
        <source>Hand action done</source>
        <translation>Azione della mano eseguita</translation>
    </message>
    <message>
        <source>Open the gaze screen</source>
        <translation>Apri lo schermo a controllo oculare</translation>
    </message>
    <message>
        <source>Paused: the trial holds at the next question.</source>
        <translation>In pausa: la prova si ferma alla domanda successiva.</translation>
    </message>
    <message>
        <source>Resumed.</source>
        <translation>Ripresa.</translation>
    </message>
    <message>
        <source>Trial aborted: stimulation off, brakes locked.</source>
        <translation>Prova interrotta: stimolazione disattivata, freni bloccati.</translation>
    </message>
    <message>
        <source>Trial started: %1.</source>
        <translation>Prova avviata: %1.</translation>
    </message>
    <message>
        <source>Not started: %1</source>
        <translation>Non avviata: %1</translation>
    </message>
    <message>
        <source>Set-up ready (calibration RMS %1 cm, shoulder fit %2 %).</source>
        <translation>Configurazione pronta (calibrazione RMS %1 cm, adattamento spalla %2 %).</translation>
    </message>
    <message>
        <source>No set-up yet: run the set-up wizard or load a calibration.json.</source>
        <translation>Nessuna configurazione: esegua la procedura guidata o carichi un calibration.json.</translation>
    </message>
    <message>
        <source>Not started: no task %1.</source>
        <translation>Non avviata: nessuna attività %1.</translation>
    </message>
</context>
<context>
    <name>reachstim::plots::MonitorView</name>
    <message>
        <source>shoulder flexion θu</source>
        <translation>flessione della spalla θu</translation>
    </message>
    <message>
        <source>shoulder rotation φu</source>
        <translation>rotazione della spalla φu</translation>
    </message>
    <message>
        <source>elbow θf</source>
        <translation>gomito θf</translation>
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
        <translation>bicipite</translation>
    </message>
    <message>
        <source>deltoid ant.</source>
        <translation>deltoide ant.</translation>
    </message>
    <message>
        <source>deltoid post.</source>
        <translation>deltoide post.</translation>
    </message>
    <message>
        <source>deltoid med.</source>
        <translation>deltoide med.</translation>
    </message>
    <message>
        <source>time (min:s)</source>
        <translation>tempo (min:s)</translation>
    </message>
    <message>
        <source>angle (deg)</source>
        <translation>angolo (gradi)</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>riferimento</translation>
    </message>
    <message>
        <source>charge (norm.)</source>
        <translation>carica (norm.)</translation>
    </message>
    <message>
        <source>brakes
up = locked</source>
        <translation>freni
su = attivi</translation>
    </message>
</context>
<context>
    <name>reachstim::plots::ProgressView</name>
    <message>
        <source>positioning error (cm)</source>
        <translation>errore di posizionamento (cm)</translation>
    </message>
    <message>
        <source>task time (s)</source>
        <translation>tempo dell&apos;attività (s)</translation>
    </message>
    <message>
        <source>stimulation (% of range)</source>
        <translation>stimolazione (% dell&apos;intervallo)</translation>
    </message>
    <message>
        <source>via exoskeleton</source>
        <translation>da esoscheletro</translation>
    </message>
    <message>
        <source>via tracker</source>
        <translation>da tracker</translation>
    </message>
    <message>
        <source>active time per trial</source>
        <translation>tempo attivo per prova</translation>
    </message>
    <message>
        <source>mean charge in the calibrated range</source>
        <translation>carica media nell&apos;intervallo calibrato</translation>
    </message>
    <message>
        <source>Progress over sessions</source>
        <translation>Andamento nelle sessioni</translation>
    </message>
    <message>
        <source>Progress over sessions: patient %1</source>
        <translation>Andamento nelle sessioni: paziente %1</translation>
    </message>
</context>
<context>
    <name>reachstim::reports::ReportText</name>
    <message>
        <source>yes</source>
        <translation>sì</translation>
    </message>
    <message>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation>Angoli articolari</translation>
    </message>
    <message>
        <source>time s</source>
        <translation>tempo s</translation>
    </message>
    <message>
        <source>angle deg</source>
        <translation>angolo gradi</translation>
    </message>
    <message>
        <source>Pulse charges</source>
        <translation>Cariche degli impulsi</translation>
    </message>
    <message>
        <source>charge uC</source>
        <translation>carica uC</translation>
    </message>
    <message>
        <source>ReachStim session %1, patient %2</source>
        <translation>Sessione ReachStim %1, paziente %2</translation>
    </message>
    <message>
        <source>Patient and session</source>
        <translation>Paziente e sessione</translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation>Paziente: %1</translation>
    </message>
    <message>
        <source>Session: %1 on %2</source>
        <translation>Sessione: %1 del %2</translation>
    </message>
    <message>
        <source>Therapist: %1</source>
        <translation>Terapista: %1</translation>
    </message>
    <message>
        <source>Exoskeleton: %1</source>
        <translation>Esoscheletro: %1</translation>
    </message>
    <message>
        <source>Electrodes: %1</source>
        <translation>Elettrodi: %1</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>Note: %1</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Calibrazione</translation>
    </message>
    <message>
        <source>No calibration stored with this session.</source>
        <translation>Nessuna calibrazione salvata con questa sessione.</translation>
    </message>
    <message>
        <source>%1 (format %2, %3, %4)</source>
        <translation>%1 (formato %2, %3, %4)</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>accettata</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>rifiutata</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Prove</translation>
    </message>
    <message>
        <source>trial</source>
        <translation>prova</translation>
    </message>
    <message>
        <source>task</source>
        <translation>attività</translation>
    </message>
    <message>
        <source>outcome</source>
        <translation>esito</translation>
    </message>
    <message>
        <source>duration s</source>
        <translation>durata s</translation>
    </message>
    <message>
        <source>movements</source>
        <translation>movimenti</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>campioni</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>persi</translation>
    </message>
    <message>
        <source>No trial recorded in this session.</source>
        <translation>Nessuna prova registrata in questa sessione.</translation>
    </message>
    <message>
        <source>Trial %1: %2 (%3)</source>
        <translation>Prova %1: %2 (%3)</translation>
    </message>
    <message>
        <source>movement</source>
        <translation>movimento</translation>
    </message>
    <message>
        <source>error exo cm</source>
        <translation>errore eso cm</translation>
    </message>
    <message>
        <source>error tracker cm</source>
        <translation>errore tracker cm</translation>
    </message>
    <message>
        <source>slips</source>
        <translation>slittamenti</translation>
    </message>
    <message>
        <source>No movement finished.</source>
        <translation>Nessun movimento completato.</translation>
    </message>
    <message>
        <source>page %1</source>
        <translation>pagina %1</translation>
    </message>
    <message>
        <source>%1, printed %2</source>
        <translation>%1, stampato il %2</translation>
    </message>
    <message>
        <source>ReachStim progress, patient %1</source>
        <translation>Andamento ReachStim, paziente %1</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paziente</translation>
    </message>
    <message>
        <source>No session stored for this patient.</source>
        <translation>Nessuna sessione salvata per questo paziente.</translation>
    </message>
    <message>
        <source>Sessions: %1, from %2 to %3</source>
        <translation>Sessioni: %1, dal %2 al %3</translation>
    </message>
    <message>
        <source>Figures over the completed trials of each session.</source>
        <translation>Valori calcolati sulle prove completate di ogni sessione.</translation>
    </message>
    <message>
        <source>Task time: summed active controller time of a trial, mean over trials.</source>
        <translation>Tempo dell&apos;attività: tempo attivo del controllore sommato per prova, media sulle prove.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sessioni</translation>
    </message>
    <message>
        <source>date</source>
        <translation>data</translation>
    </message>
    <message>
        <source>trials</source>
        <translation>prove</translation>
    </message>
    <message>
        <source>level %</source>
        <translation>livello %</translation>
    </message>
    <message>
        <source>Progress over sessions</source>
        <translation>Andamento nelle sessioni</translation>
    </message>
    <message>
        <source>days since %1</source>
        <translation>giorni dal %1</translation>
    </message>
    <message>
        <source>Positioning error</source>
        <translation>Errore di posizionamento</translation>
    </message>
    <message>
        <source>error cm</source>
        <translation>errore cm</translation>
    </message>
    <message>
        <source>via exoskeleton</source>
        <translation>da esoscheletro</translation>
    </message>
    <message>
        <source>via tracker</source>
        <translation>da tracker</translation>
    </message>
    <message>
        <source>Task time</source>
        <translation>Tempo dell&apos;attività</translation>
    </message>
    <message>
        <source>active time per trial</source>
        <translation>tempo attivo per prova</translation>
    </message>
    <message>
        <source>Stimulation needed</source>
        <translation>Stimolazione necessaria</translation>
    </message>
    <message>
        <source>level % of range</source>
        <translation>livello % dell&apos;intervallo</translation>
    </message>
    <message>
        <source>mean charge in the calibrated range</source>
        <translation>carica media nell&apos;intervallo calibrato</translation>
    </message>
    <message>
        <source>Positioning error: mean distance between reached and target hand position, per movement.</source>
        <translation>Errore di posizionamento: distanza media tra la posizione della mano raggiunta e quella obiettivo, per movimento.</translation>
    </message>
    <message>
        <source>Stimulation level: mean pulse charge during the movements, in percent of the</source>
        <translation>Livello di stimolazione: carica media degli impulsi durante i movimenti, in percentuale dell&apos;</translation>
    </message>
    <message>
        <source>    muscle&apos;s calibrated range (0 = motor threshold, 100 = tolerance limit).</source>
        <translation>    intervallo calibrato di ciascun muscolo (0 = soglia motoria, 100 = limite di tolleranza).</translation>
    </message>
    <message>
        <source>Dose: pulse charge times 0.04 s, summed over the muscles and samples of a movement.</source>
        <translation>Dose: carica dell&apos;impulso per 0,04 s, sommata su muscoli e campioni di un movimento.</translation>
    </message>
    <message>
        <source>done</source>
        <translation>completate</translation>
    </message>
    <message>
        <source>exo cm</source>
        <translation>eso cm</translation>
    </message>
    <message>
        <source>tracker cm</source>
        <translation>tracker cm</translation>
    </message>
    <message>
        <source>dose uC*s</source>
        <translation>dose uC*s</translation>
    </message>
    <message>
        <source>Arm: upper arm %1 cm, forearm %2 cm, forearm link rotation %3 deg</source>
        <translation>Braccio: braccio %1 cm, avambraccio %2 cm, rotazione del segmento dell&apos;avambraccio %3 gradi</translation>
    </message>
    <message>
        <source>Kinematic calibration: RMS %1 cm over the poses</source>
        <translation>Calibrazione cinematica: RMS %1 cm sulle pose</translation>
    </message>
    <message>
        <source>Shoulder model: dead time %1 samples (%2 ms), fit %3 %</source>
        <translation>Modello della spalla: tempo morto %1 campioni (%2 ms), adattamento %3 %</translation>
    </message>
    <message>
        <source>%1: threshold %2 uC, maximum %3 uC</source>
        <translation>%1: soglia %2 uC, massimo %3 uC</translation>
    </message>
    <message>
        <source>Rest pose (deg): %1</source>
        <translation>Posizione di riposo (gradi): %1</translation>
    </message>
    <message>
        <source>Mouth pose (deg): %1</source>
        <translation>Posizione alla bocca (gradi): %1</translation>
    </message>
    <message>
        <source>Set-up time: %1 s</source>
        <translation>Durata della configurazione: %1 s</translation>
    </message>
    <message>
        <source>(its values are in the appendix)</source>
        <translation>(i suoi valori sono in appendice)</translation>
    </message>
    <message>
        <source>Appendix: calibration values</source>
        <translation>Appendice: valori di calibrazione</translation>
    </message>
    <message>
        <source>Task success: %1</source>
        <translation>Compito riuscito: %1</translation>
    </message>
    <message>
        <source>no: the trial did not complete (%1)</source>
        <translation>no: la prova non è stata completata (%1)</translation>
    </message>
    <message>
        <source>no: no movement finished</source>
        <translation>no: nessun movimento è stato completato</translation>
    </message>
    <message>
        <source>no: movement %1 (%2) ended without a valid tracker reading</source>
        <translation>no: il movimento %1 (%2) è terminato senza una misura valida del tracker</translation>
    </message>
    <message>
        <source>no: movement %1 (%2) ended %3 cm from its target via the tracker (%4 of %5 movements beyond 3 cm)</source>
        <translation>no: il movimento %1 (%2) è terminato a %3 cm dal bersaglio secondo il tracker (%4 di %5 movimenti oltre 3 cm)</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PlacementControl</name>
    <message>
        <source>Release brakes for placement</source>
        <translation>Sbloccare i freni per il posizionamento</translation>
    </message>
    <message>
        <source>Lock brakes (arm placed)</source>
        <translation>Bloccare i freni (braccio posizionato)</translation>
    </message>
    <message>
        <source>Brakes locked (safety stop).</source>
        <translation>Freni bloccati (arresto di sicurezza).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Brakes released:&lt;/b&gt; move the arm by hand. They lock again in %1 s, or press Lock.</source>
        <translation>&lt;b&gt;Freni sbloccati:&lt;/b&gt; muovere il braccio a mano. Si bloccano di nuovo tra %1 s, oppure premere Blocca.</translation>
    </message>
    <message>
        <source>Brakes locked again after the time-out: release them again to go on.</source>
        <translation>Freni di nuovo bloccati dopo il tempo limite: sbloccarli di nuovo per continuare.</translation>
    </message>
    <message>
        <source>Brakes locked.</source>
        <translation>Freni bloccati.</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PoseCoverageView</name>
    <message>
        <source>from above</source>
        <translation>dall&apos;alto</translation>
    </message>
    <message>
        <source>from the side</source>
        <translation>di lato</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PosePage</name>
    <message>
        <source>to do</source>
        <translation>da fare</translation>
    </message>
    <message>
        <source>recording…</source>
        <translation>registrazione…</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>registrata</translation>
    </message>
    <message>
        <source>failed: redo</source>
        <translation>non riuscita: ripetere</translation>
    </message>
    <message>
        <source>Kinematic calibration</source>
        <translation>Calibrazione cinematica</translation>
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
        <translation>Stato</translation>
    </message>
    <message>
        <source>Move the arm there (simulated hands)</source>
        <translation>Porta il braccio lì (mani simulate)</translation>
    </message>
    <message>
        <source>Record pose</source>
        <translation>Registra posa</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Redo pose %1</source>
        <translation>Ripeti posa %1</translation>
    </message>
    <message>
        <source>Record pose %1</source>
        <translation>Registra posa %1</translation>
    </message>
    <message>
        <source>Safety stop: every brake is locked. Reset in the main window.</source>
        <translation>Arresto di sicurezza: tutti i freni sono bloccati. Ripristinare nella finestra principale.</translation>
    </message>
    <message>
        <source>Recording pose %1: hold the arm still…</source>
        <translation>Registrazione posa %1: tenere fermo il braccio…</translation>
    </message>
    <message>
        <source>Next: pose %1 of %2 — shoulder elevation %3°, rotation %4°, elbow %5°.</source>
        <translation>Prossima: posa %1 di %2 – elevazione della spalla %3°, rotazione %4°, gomito %5°.</translation>
    </message>
    <message>
        <source>Fit refused: %1</source>
        <translation>Adattamento rifiutato: %1</translation>
    </message>
    <message>
        <source>Fit: RMS %1 cm%2 — upper arm %3 cm, forearm %4 cm, humeral rotation %5°.</source>
        <translation>Adattamento: RMS %1 cm%2 – braccio %3 cm, avambraccio %4 cm, rotazione omerale %5°.</translation>
    </message>
    <message>
        <source> (above %1 cm: check the tracker and redo the worst poses)</source>
        <translation> (oltre %1 cm: controllare il tracker e ripetere le pose peggiori)</translation>
    </message>
    <message>
        <source>The fit runs once every pose is recorded.</source>
        <translation>L&apos;adattamento parte quando tutte le pose sono registrate.</translation>
    </message>
    <message>
        <source>Kinematic calibration: RMS %1 cm over %2 poses</source>
        <translation>Calibrazione cinematica: RMS %1 cm su %2 pose</translation>
    </message>
    <message>
        <source>Kinematic calibration: not complete</source>
        <translation>Calibrazione cinematica: non completata</translation>
    </message>
    <message>
        <source>brakes cannot hold it: hold it and redo</source>
        <translation>i freni non lo tengono: sostenerlo e ripetere</translation>
    </message>
    <message>
        <source>Place the unlocked arm at each suggested pose, then let go: the brakes hold it while it records, with the arm&apos;s weight resting in the shells as in use. Twelve poses fit the arm lengths and the camera&apos;s position (nine parameters).</source>
        <translation>Portare il braccio sbloccato in ogni posa suggerita, poi lasciarlo: i freni lo tengono durante la registrazione, con il peso del braccio appoggiato nei gusci come nell&apos;uso. Dodici pose stimano le lunghezze del braccio e la posizione della telecamera (nove parametri).</translation>
    </message>
    <message>
        <source>Recording pose %1: hands off, the brakes hold the arm…</source>
        <translation>Registrazione della posa %1: mani lontane, i freni tengono il braccio…</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::PreflightPage</name>
    <message>
        <source>Before the set-up</source>
        <translation>Prima della configurazione</translation>
    </message>
    <message>
        <source>The exoskeleton is strapped on, the electrodes are on biceps and anterior, medial and posterior deltoid, the camera sees the hand marker.</source>
        <translation>L&apos;esoscheletro è allacciato, gli elettrodi sono su bicipite e deltoide anteriore, medio e posteriore, la telecamera vede il marker della mano.</translation>
    </message>
    <message>
        <source>Backend: %1.</source>
        <translation>Backend: %1.</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nessuno</translation>
    </message>
    <message>
        <source>Preflight: no problems found. Next starts the threshold search.</source>
        <translation>Controllo preliminare: nessun problema. Avanti avvia la ricerca delle soglie.</translation>
    </message>
    <message>
        <source>Preflight found problems; fix them first:&lt;ul&gt;&lt;li&gt;%1&lt;/li&gt;&lt;/ul&gt;</source>
        <translation>Il controllo preliminare ha trovato problemi; li risolva prima:&lt;ul&gt;&lt;li&gt;%1&lt;/li&gt;&lt;/ul&gt;</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::ShoulderPage</name>
    <message>
        <source>Shoulder identification</source>
        <translation>Identificazione della spalla</translation>
    </message>
    <message>
        <source>The medial deltoid steps from 20 % to 80 % of its range with the elevation brake released. The identified model&apos;s response is drawn over the recording; the controller is designed from it.</source>
        <translation>Il deltoide medio viene stimolato con un gradino dal 20 % all&apos;80 % del suo intervallo, con il freno di elevazione sbloccato. La risposta del modello identificato è tracciata sopra la registrazione; da essa si progetta il controllore.</translation>
    </message>
    <message>
        <source>measured θu</source>
        <translation>θu misurato</translation>
    </message>
    <message>
        <source>identified model</source>
        <translation>modello identificato</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tempo (s)</translation>
    </message>
    <message>
        <source>shoulder elevation (°)</source>
        <translation>elevazione della spalla (°)</translation>
    </message>
    <message>
        <source>Move the arm to the rest pose (simulated hands)</source>
        <translation>Porta il braccio nella posizione di riposo (mani simulate)</translation>
    </message>
    <message>
        <source>Record step response</source>
        <translation>Registra risposta al gradino</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <source>Accept model and controller</source>
        <translation>Accetta modello e controllore</translation>
    </message>
    <message>
        <source>Record again</source>
        <translation>Registra di nuovo</translation>
    </message>
    <message>
        <source>Safety stop: stimulation is off and every brake is locked. Reset in the main window.</source>
        <translation>Arresto di sicurezza: la stimolazione è disattivata e tutti i freni sono bloccati. Ripristinare nella finestra principale.</translation>
    </message>
    <message>
        <source>Recording: charge %1 → %2 µC…</source>
        <translation>Registrazione: carica %1 → %2 µC…</translation>
    </message>
    <message>
        <source>Identification failed: %1. Record again.</source>
        <translation>Identificazione non riuscita: %1. Registrare di nuovo.</translation>
    </message>
    <message>
        <source>Fit %1 %, delay %2 samples (%3 ms); b0 = %4 rad/µC, a1 = %5, a2 = %6.%7</source>
        <translation>Adattamento %1 %, ritardo %2 campioni (%3 ms); b0 = %4 rad/µC, a1 = %5, a2 = %6.%7</translation>
    </message>
    <message>
        <source> Accepted.</source>
        <translation> Accettato.</translation>
    </message>
    <message>
        <source>Place the arm at rest, then record the step response.</source>
        <translation>Porti il braccio a riposo, poi registri la risposta al gradino.</translation>
    </message>
    <message>
        <source>%1 %2 %3i</source>
        <translation>%1 %2 %3i</translation>
    </message>
    <message>
        <source>Closed-loop poles (z): %1, and %2 at the origin</source>
        <translation>Poli ad anello chiuso (z): %1, e %2 nell&apos;origine</translation>
    </message>
    <message>
        <source>Shoulder model: fit %1 %, delay %2 samples</source>
        <translation>Modello della spalla: adattamento %1 %, ritardo %2 campioni</translation>
    </message>
    <message>
        <source>Shoulder model: not accepted</source>
        <translation>Modello della spalla: non accettato</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::SummaryPage</name>
    <message>
        <source>Set-up complete</source>
        <translation>Configurazione completata</translation>
    </message>
    <message>
        <source>These results are used by every trial of this session.</source>
        <translation>Questi risultati valgono per tutte le prove di questa sessione.</translation>
    </message>
    <message>
        <source>Stored as %1</source>
        <translation>Salvato come %1</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::TeachInPage</name>
    <message>
        <source>Teach-in</source>
        <translation>Memorizzazione delle posizioni</translation>
    </message>
    <message>
        <source>Put the arm where the hand reaches the mouth, and where it rests on the table; each is recorded with the brakes holding the arm.</source>
        <translation>Porti il braccio dove la mano raggiunge la bocca e dove poggia sul tavolo; ogni posizione viene registrata con i freni che tengono il braccio.</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>riposo</translation>
    </message>
    <message>
        <source>mouth</source>
        <translation>bocca</translation>
    </message>
    <message>
        <source>Move the arm to the %1 pose (simulated hands)</source>
        <translation>Porta il braccio nella posizione «%1» (mani simulate)</translation>
    </message>
    <message>
        <source>Teach %1 here</source>
        <translation>Memorizza «%1» qui</translation>
    </message>
    <message>
        <source>recording…</source>
        <translation>registrazione…</translation>
    </message>
    <message>
        <source>θu %1°, φu %2°, θf %3°</source>
        <translation>θu %1°, φu %2°, θf %3°</translation>
    </message>
    <message>
        <source>not taught</source>
        <translation>non memorizzata</translation>
    </message>
    <message>
        <source>Rest and mouth poses taught</source>
        <translation>Posizioni di riposo e bocca memorizzate</translation>
    </message>
    <message>
        <source>Teach-in: not complete</source>
        <translation>Memorizzazione: non completata</translation>
    </message>
    <message>
        <source>Not taught: %1</source>
        <translation>Non memorizzata: %1</translation>
    </message>
</context>
<context>
    <name>reachstim::wizard::ThresholdPage</name>
    <message>
        <source>Biceps</source>
        <translation>Bicipite</translation>
    </message>
    <message>
        <source>Deltoid, anterior</source>
        <translation>Deltoide anteriore</translation>
    </message>
    <message>
        <source>Deltoid, posterior</source>
        <translation>Deltoide posteriore</translation>
    </message>
    <message>
        <source>Deltoid, medial</source>
        <translation>Deltoide medio</translation>
    </message>
    <message>
        <source>elbow flexion</source>
        <translation>flessione del gomito</translation>
    </message>
    <message>
        <source>rotation inwards</source>
        <translation>rotazione interna</translation>
    </message>
    <message>
        <source>rotation outwards</source>
        <translation>rotazione esterna</translation>
    </message>
    <message>
        <source>shoulder elevation</source>
        <translation>elevazione della spalla</translation>
    </message>
    <message>
        <source>%1 µC</source>
        <translation>%1 µC</translation>
    </message>
    <message>
        <source>Stimulation thresholds</source>
        <translation>Soglie di stimolazione</translation>
    </message>
    <message>
        <source>For each muscle: place the arm, start the slow ramp, press &quot;Motion visible&quot; at the first visible contraction and &quot;Maximum tolerated&quot; when the patient says it is enough.</source>
        <translation>Per ogni muscolo: posizioni il braccio, avvii la rampa lenta, prema «Movimento visibile» alla prima contrazione visibile e «Massimo tollerato» quando il paziente dice che basta.</translation>
    </message>
    <message>
        <source>Muscle</source>
        <translation>Muscolo</translation>
    </message>
    <message>
        <source>Moves</source>
        <translation>Movimento</translation>
    </message>
    <message>
        <source>Onset</source>
        <translation>Soglia</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Massimo</translation>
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
        <translation>Carica:</translation>
    </message>
    <message>
        <source>Move the arm into position (simulated hands)</source>
        <translation>Porta il braccio in posizione (mani simulate)</translation>
    </message>
    <message>
        <source>Start ramp</source>
        <translation>Avvia rampa</translation>
    </message>
    <message>
        <source>Motion visible</source>
        <translation>Movimento visibile</translation>
    </message>
    <message>
        <source>Maximum tolerated</source>
        <translation>Massimo tollerato</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <source>no stimulation</source>
        <translation>nessuna stimolazione</translation>
    </message>
    <message>
        <source>Joint moved %1° in the muscle&apos;s direction</source>
        <translation>L&apos;articolazione si è mossa di %1° nella direzione del muscolo</translation>
    </message>
    <message>
        <source>The patient says: &quot;That is enough.&quot;</source>
        <translation>Il paziente dice: «Basta così.»</translation>
    </message>
    <message>
        <source>Safety stop: stimulation is off and every brake is locked. Reset in the main window.</source>
        <translation>Arresto di sicurezza: la stimolazione è disattivata e tutti i freni sono bloccati. Ripristinare nella finestra principale.</translation>
    </message>
    <message>
        <source>The therapist is moving the arm…</source>
        <translation>Il terapista sta muovendo il braccio…</translation>
    </message>
    <message>
        <source>The search limit is reached: press &quot;Maximum tolerated&quot; or Stop.</source>
        <translation>Il limite di ricerca è raggiunto: premere «Massimo tollerato» o Stop.</translation>
    </message>
    <message>
        <source>All muscles done. Redo one by selecting it, or go on.</source>
        <translation>Tutti i muscoli completati. Per ripeterne uno, lo selezioni; altrimenti prosegua.</translation>
    </message>
    <message>
        <source>Selected: %1.</source>
        <translation>Selezionato: %1.</translation>
    </message>
    <message>
        <source>Thresholds: not complete</source>
        <translation>Soglie: non completate</translation>
    </message>
    <message>
        <source>%1 %2–%3 µC</source>
        <translation>%1 %2–%3 µC</translation>
    </message>
    <message>
        <source>Thresholds: %1</source>
        <translation>Soglie: %1</translation>
    </message>
    <message>
        <source>%1; the muscle visibly contracts.</source>
        <translation>%1; il muscolo si contrae visibilmente.</translation>
    </message>
    <message>
        <source>%1 (brake)</source>
        <translation>%1 (freno)</translation>
    </message>
    <message>
        <source>The contraction is seen: the brake holds the joint while the ramp goes on to the maximum tolerated charge.</source>
        <translation>La contrazione è visibile: il freno tiene l&apos;articolazione mentre la rampa prosegue fino alla carica massima tollerata.</translation>
    </message>
    <message>
        <source>The ramp ended where the muscle began to push the joint through its locked brake: that charge is its maximum (marked &quot;brake&quot;).</source>
        <translation>La rampa si è fermata dove il muscolo ha iniziato a spingere l&apos;articolazione attraverso il freno bloccato: quella carica è il suo massimo (segnato «freno»).</translation>
    </message>
</context>
</TS>

#pragma once
// `reachstim-cli trial --stimulator SPEC --exoskeleton SPEC --calibration FILE`: the task on real devices
// (or the emulator's), on the wall clock, from an earlier set-up. With --tracker SPEC the camera tracks
// the hand and locates the task's objects; without it the tracker columns stay empty and the objects
// come from --object NAME=X,Y,Z (global frame, m), which also overrides what a camera sees.

#include "app/cli/trial_runner.h"

#include <QJsonObject>
#include <QString>

namespace reachstim::cli {

struct HardwareTrialRequest {
  std::string stimulator;   // rehastim1:PORT
  std::string exoskeleton;  // exoboard:PORT[@BAUD]
  std::string tracker;      // kinect1[:DIR], replay:DIR; empty: no camera
  std::string subject;      // names the trial in the files
  QString out;              // the report folder
};

// Names of the objects `task` moves to that `objects` lacks, for the error before any device is opened.
std::vector<std::string> missingObjects(const tasks::TaskDefinition& task,
                                        const std::map<std::string, Eigen::Vector3d>& objects);

// Opens the devices, runs the task once (options.calibration is required) and writes the report files.
// Returns the exit code: 0 with the summary on stdout when the trial ended by itself; 1 with one line on
// stderr when the devices could not be opened, or when the trial ended in the safe state (the line names
// the device and what happened; the files written so far stay).
int runHardwareTrial(const HardwareTrialRequest& request, const tasks::TaskDefinition& task,
                     const TrialRunOptions& options);

}  // namespace reachstim::cli

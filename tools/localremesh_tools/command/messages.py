"""What ParaView reports while the command runs: its errors and warnings collected as
one line each, and the progress bar on stderr."""
import re
import sys


class Messages:
    """Collects VTK/ParaView errors and warnings (instead of their multi-line printout)."""

    def __init__(self):
        from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
        self.window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self.window)
        self.seen = 0

    def take(self):
        """(errors, warnings, other text) reported since the last call, one line each."""
        text = self.window.GetOutput()
        new, self.seen = text[self.seen:], len(text)
        errors, warnings, info = [], [], []
        for block in re.split(r"\n\s*\n", new):
            lines = [l.strip() for l in block.strip().splitlines() if l.strip()]
            if not lines:
                continue
            head = lines[0]
            kind = re.match(r"^(ERROR|Warning|Generic Warning): In ", head)
            message = " ".join(lines[1:] if kind else lines) or head
            message = re.sub(r"^vtk\w+ \(0x[0-9a-f]+\): ", "", message)
            if kind is None:
                info.append(message)  # plain text: a filter's report
            else:
                (errors if kind.group(1) == "ERROR" else warnings).append(message)
        return errors, warnings, info



class Progress:
    """A progress bar on stderr, fed by ParaView's progress handler (what the GUI's bar
    follows); each stage's start and end come from its client-side algorithm."""

    def __init__(self, stages):
        from paraview import servermanager
        from vtkmodules.vtkCommonCore import vtkCommand
        self.labels = {algorithm.GetClassName(): label for label, algorithm in stages}
        self.current, self.shown = None, -1
        self.handler = servermanager.ActiveConnection.Session.GetProgressHandler()
        self.tags = [(self.handler, self.handler.AddObserver(vtkCommand.ProgressEvent, self.on_progress))]
        for label, algorithm in stages:
            self.tags.append((algorithm, algorithm.AddObserver(
                vtkCommand.StartEvent, lambda *_, label=label: self.draw(label, 0))))
            self.tags.append((algorithm, algorithm.AddObserver(
                vtkCommand.EndEvent, lambda *_, label=label: (self.draw(label, 100), self.end_line()))))

    def on_progress(self, handler, _event):
        text = handler.GetLastProgressText()
        if text in self.labels:
            self.draw(self.labels[text], int(handler.GetLastProgress()))

    def draw(self, label, value):
        if label != self.current:
            self.end_line()
            self.current, self.shown = label, -1
        if value > self.shown:
            self.shown = value
            filled = value * 30 // 100
            sys.stderr.write("\r%-24s [%s%s] %3d%%" % (label[:24], "#" * filled, "." * (30 - filled), value))
            sys.stderr.flush()

    def end_line(self):
        if self.current is not None:
            sys.stderr.write("\n")
            sys.stderr.flush()
            self.current = None

    def close(self):
        for subject, tag in self.tags:
            subject.RemoveObserver(tag)
        self.end_line()


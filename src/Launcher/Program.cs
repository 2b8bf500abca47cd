return await MMILauncher.Hosting.LauncherCommandLine.RunAsync(args).ConfigureAwait(false);

using MMILauncher.Hosting;

return await LauncherCommandLine.RunAsync(args).ConfigureAwait(false);

<ServerManagerConfiguration></ServerManagerConfiguration>
